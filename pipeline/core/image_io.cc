/// @file
/// PNG through libpng, float TIFF through libtiff (pipeline/core/image_io.h).
///
/// Reading a PNG takes one of two paths. The common case of this project, a non-interlaced 8-
/// or 16-bit grayscale file (every mask and B-mode image), is decoded here: the chunks are
/// walked and CRC-checked, the whole zlib stream is inflated at once by libdeflate and the rows
/// are unfiltered straight into the cv::Mat. libpng inflates one row per call and copies every
/// row twice; on a 120-mask sweep the direct path is several times faster (bench/startup.sh).
/// Every other file, and any irregularity on the direct path (a bad CRC, an unknown critical
/// chunk, a short or long stream, a bad filter byte), goes to libpng, whose decision and
/// message then apply: both paths accept the same files and give the same pixels
/// (tests/pipeline/core/image_io_test.cc checks them against each other and against OpenCV).
///
/// libpng reports errors by longjmp: the functions that call it (DecodePng, EncodePng) hold
/// only trivially destructible locals, and everything with a destructor lives in their callers.

#include "pipeline/core/image_io.h"

#include "pipeline/core/lazy_library.h"
#include <libdeflate.h>
#include <png.h>
#include <zlib.h>
#include <sys/mman.h>
#include <tiffio.h>

#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace bifurc {
namespace {

// ---- PNG -------------------------------------------------------------------------------------

// libpng state of one read or write; closed by the destructor on every path.
struct PngFile {
  FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  bool writing = false;
  char message[256] = "";
  std::string too_large;  // DecodePng: the image cannot come out of the file (why)

  ~PngFile() {
    if (png != nullptr) {
      if (writing) {
        png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
      } else {
        png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
      }
    }
    if (file != nullptr) std::fclose(file);
  }
};

// libpng's error callback: keep the message, return to the setjmp point.
void PngError(png_structp png, png_const_charp message) {
  auto* f = static_cast<PngFile*>(png_get_error_ptr(png));
  std::snprintf(f->message, sizeof(f->message), "%s", message);
  png_longjmp(png, 1);
}

// Warnings (an unknown ancillary chunk, a bad CRC in one) do not stop a read.
void PngWarning(png_structp, png_const_charp) {}

// The whole file in memory.
struct MemoryReader {
  const uint8_t* data = nullptr;
  size_t size = 0;
  size_t offset = 0;
};

// libpng's read callback over a MemoryReader.
void ReadFromMemory(png_structp png, png_bytep out, size_t length) {
  auto* m = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (length > m->size - m->offset) png_error(png, "file truncated");
  std::memcpy(out, m->data + m->offset, length);
  m->offset += length;
}

// Whether `bytes` of pixels can come out of a file of `file_bytes` compressed bytes: deflate
// expands at most about 1032:1 (PNG and TIFF), LZW about 2730:1 (TIFF). A header of a few
// bytes claiming a huge image would otherwise allocate gigabytes before the data is read
// (found by the float_tiff fuzz target: 201 bytes claiming 65288 x 63488 floats, 16.6 GB).
bool FitsTheFile(double bytes, double file_bytes) { return bytes <= 4096.0 * file_bytes + 65536.0; }

std::string TooLargeReason(uint64_t width, uint64_t height, double bytes) {
  char text[160];
  std::snprintf(text, sizeof(text), "image size %llux%llu needs %.0f bytes, more than the file can hold",
                static_cast<unsigned long long>(width), static_cast<unsigned long long>(height), bytes);
  return text;
}

// Decodes the PNG in m (signature already checked) with libpng into *out; false (message
// set) on a libpng error, or (too_large set) when the image cannot come out of the file.
bool DecodePng(PngFile* f, MemoryReader* m, cv::Mat* out, std::vector<png_bytep>* rows) {
  if (setjmp(png_jmpbuf(f->png))) return false;
  png_set_read_fn(f->png, m, ReadFromMemory);
  png_set_user_limits(f->png, 1u << 15, 1u << 15);  // no gigapixel allocations from a header
  png_read_info(f->png, f->info);
  const int color_type = png_get_color_type(f->png, f->info);
  const int bit_depth = png_get_bit_depth(f->png, f->info);
  // Samples as stored, widened to whole bytes, colour in OpenCV's BGR order.
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(f->png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(f->png);
  if (color_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(f->png);  // BGRA, as OpenCV
  if (bit_depth == 16) png_set_swap(f->png);  // PNG is big-endian
  if (color_type & PNG_COLOR_MASK_COLOR) png_set_bgr(f->png);
  png_set_interlace_handling(f->png);
  png_read_update_info(f->png, f->info);

  const int width = static_cast<int>(png_get_image_width(f->png, f->info));
  const int height = static_cast<int>(png_get_image_height(f->png, f->info));
  const int channels = png_get_channels(f->png, f->info);
  const int depth = png_get_bit_depth(f->png, f->info) == 16 ? CV_16U : CV_8U;
  const double bytes = static_cast<double>(width) * height * channels * (depth == CV_16U ? 2 : 1);
  if (!FitsTheFile(bytes, static_cast<double>(m->size))) {
    f->too_large = TooLargeReason(width, height, bytes);
    return false;
  }
  out->create(height, width, CV_MAKETYPE(depth, channels));
  rows->resize(height);
  for (int r = 0; r < height; ++r) (*rows)[r] = out->ptr<png_byte>(r);
  png_read_image(f->png, rows->data());
  png_read_end(f->png, nullptr);
  return true;
}

uint32_t BigEndian32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

bool ChunkIs(const uint8_t* type, const char* name) { return std::memcmp(type, name, 4) == 0; }

// PNG's Paeth predictor (PNG specification, section 9.4).
inline int Paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

// Undoes the filter of one row in place (`prior`: the previous unfiltered row, or null for the
// first row); bpp bytes per pixel. False for an unknown filter type.
bool Unfilter(int type, uint8_t* row, const uint8_t* prior, size_t length, int bpp) {
  switch (type) {
    case 0:
      return true;
    case 1:  // Sub: running byte sums per byte lane, carried in registers
      if (bpp == 1) {
        uint8_t a = 0;
        for (size_t i = 0; i < length; ++i) row[i] = a = static_cast<uint8_t>(row[i] + a);
      } else {
        uint8_t a0 = 0, a1 = 0;
        for (size_t i = 0; i + 1 < length; i += 2) {
          row[i] = a0 = static_cast<uint8_t>(row[i] + a0);
          row[i + 1] = a1 = static_cast<uint8_t>(row[i + 1] + a1);
        }
      }
      return true;
    case 2:  // Up
      if (prior != nullptr)
        for (size_t i = 0; i < length; ++i) row[i] = static_cast<uint8_t>(row[i] + prior[i]);
      return true;
    case 3:  // Average
      for (size_t i = 0; i < length; ++i) {
        const int left = i >= static_cast<size_t>(bpp) ? row[i - bpp] : 0;
        const int up = prior != nullptr ? prior[i] : 0;
        row[i] = static_cast<uint8_t>(row[i] + ((left + up) >> 1));
      }
      return true;
    case 4:  // Paeth
      for (size_t i = 0; i < length; ++i) {
        const bool has_left = i >= static_cast<size_t>(bpp);
        const int left = has_left ? row[i - bpp] : 0;
        const int up = prior != nullptr ? prior[i] : 0;
        const int up_left = prior != nullptr && has_left ? prior[i - bpp] : 0;
        row[i] = static_cast<uint8_t>(row[i] + Paeth(left, up, up_left));
      }
      return true;
    default:
      return false;
  }
}

// One decompressor and one scratch buffer per thread, reused from file to file.
struct DirectScratch {
  std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> inflater{
      libdeflate_alloc_decompressor(), libdeflate_free_decompressor};
  std::vector<uint8_t> compressed;
  std::vector<uint8_t> filtered;
};

// The direct path (file comment): true with *out filled for a regular non-interlaced 8- or
// 16-bit grayscale PNG; false, *out untouched, for anything else.
bool DecodeGrayPngDirect(const uint8_t* data, size_t size, cv::Mat* out) {
  thread_local DirectScratch scratch;
  uint32_t width = 0, height = 0;
  int bit_depth = 0;
  bool seen_idat = false, idat_closed = false, seen_iend = false;
  scratch.compressed.clear();
  // Chunks: length, type, data, CRC over type and data.
  for (size_t p = 8; p + 12 <= size;) {
    const uint32_t length = BigEndian32(data + p);
    if (length > size - p - 12) return false;
    const uint8_t* type = data + p + 4;
    const uint8_t* body = type + 4;
    if (libdeflate_crc32(0, type, length + 4) != BigEndian32(body + length)) return false;
    const bool first = p == 8;
    p += 12 + length;
    if (ChunkIs(type, "IHDR")) {
      if (!first || length != 13) return false;
      width = BigEndian32(body);
      height = BigEndian32(body + 4);
      bit_depth = body[8];
      const int color_type = body[9], compression = body[10], filter = body[11], interlace = body[12];
      if (color_type != 0 || (bit_depth != 8 && bit_depth != 16) || compression != 0 ||
          filter != 0 || interlace != 0 || width == 0 || height == 0 || width > (1u << 15) ||
          height > (1u << 15))
        return false;
    } else if (first) {
      return false;  // IHDR must come first
    } else if (ChunkIs(type, "IDAT")) {
      if (idat_closed) return false;
      seen_idat = true;
      scratch.compressed.insert(scratch.compressed.end(), body, body + length);
    } else if (ChunkIs(type, "IEND")) {
      seen_iend = true;
      break;
    } else {
      if (seen_idat) idat_closed = true;
      if ((type[0] & 0x20) == 0) return false;  // a critical chunk: libpng decides
    }
  }
  if (!seen_idat || !seen_iend) return false;

  // Inflate everything at once: exactly height rows of 1 filter byte + the samples.
  const int bpp = bit_depth / 8;
  const size_t row_bytes = size_t{width} * bpp;
  const size_t expected = size_t{height} * (row_bytes + 1);
  if (!FitsTheFile(static_cast<double>(expected), static_cast<double>(size))) return false;  // libpng says why
  scratch.filtered.resize(expected);
  size_t in_used = 0, out_used = 0;
  if (libdeflate_zlib_decompress_ex(scratch.inflater.get(), scratch.compressed.data(),
                                    scratch.compressed.size(), scratch.filtered.data(), expected,
                                    &in_used, &out_used) != LIBDEFLATE_SUCCESS ||
      in_used != scratch.compressed.size() || out_used != expected)
    return false;
  for (uint32_t r = 0; r < height; ++r) {
    uint8_t* row = scratch.filtered.data() + r * (row_bytes + 1);
    const uint8_t* prior = r > 0 ? row - row_bytes : nullptr;
    if (!Unfilter(row[0], row + 1, prior, row_bytes, bpp)) return false;
  }

  // Into the image: 16-bit samples from big-endian.
  out->create(static_cast<int>(height), static_cast<int>(width), bit_depth == 16 ? CV_16UC1 : CV_8UC1);
  for (uint32_t r = 0; r < height; ++r) {
    const uint8_t* row = scratch.filtered.data() + r * (row_bytes + 1) + 1;
    if (bit_depth == 8) {
      std::memcpy(out->ptr<uint8_t>(static_cast<int>(r)), row, row_bytes);
    } else {
      // Whole 16-bit loads and byte swaps (the compiler vectorises this loop).
      uint16_t* dst = out->ptr<uint16_t>(static_cast<int>(r));
      for (uint32_t u = 0; u < width; ++u) {
        uint16_t v;
        std::memcpy(&v, row + 2 * u, 2);
        dst[u] = __builtin_bswap16(v);
      }
    }
  }
  return true;
}

// Writes `image` (checked by the caller) to f->file; false (message set) on a libpng error.
bool EncodePng(PngFile* f, const cv::Mat& image, const PngWriteOptions& options, std::vector<png_bytep>* rows) {
  if (setjmp(png_jmpbuf(f->png))) return false;
  png_init_io(f->png, f->file);
  png_set_compression_level(f->png, options.compression_level);
  if (options.fast_figure) {
    png_set_filter(f->png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_strategy(f->png, Z_RLE);
  }
  const int channels = image.channels();
  const int color_type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  const int bit_depth = image.depth() == CV_16U ? 16 : 8;
  png_set_IHDR(f->png, f->info, image.cols, image.rows, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(f->png, f->info);
  if (bit_depth == 16) png_set_swap(f->png);
  if (channels > 1) png_set_bgr(f->png);
  rows->resize(image.rows);
  for (int r = 0; r < image.rows; ++r)
    (*rows)[r] = const_cast<png_bytep>(image.ptr<png_byte>(r));
  png_write_image(f->png, rows->data());
  png_write_end(f->png, nullptr);
  return true;
}

std::string OpenFailure(const char* what) { return std::string(what) + " (" + std::strerror(errno) + ")"; }

// ---- TIFF ------------------------------------------------------------------------------------

// libtiff, loaded with dlopen on the first TIFF read or write: linked normally it would load
// with seven codec libraries (WebP, zstd, LZMA, LERC, JBIG, JPEG, deflate) at the start of
// every bifurc command, and only `bifurc export --save-envelope` writes TIFF.
struct TiffApi {
  decltype(&::TIFFOpenOptionsAlloc) OpenOptionsAlloc = nullptr;
  decltype(&::TIFFOpenOptionsFree) OpenOptionsFree = nullptr;
  decltype(&::TIFFOpenOptionsSetErrorHandlerExtR) OpenOptionsSetErrorHandlerExtR = nullptr;
  decltype(&::TIFFOpenOptionsSetWarningHandlerExtR) OpenOptionsSetWarningHandlerExtR = nullptr;
  decltype(&::TIFFOpenExt) OpenExt = nullptr;
  decltype(&::TIFFClose) Close = nullptr;
  decltype(&::TIFFFlush) Flush = nullptr;
  decltype(&::TIFFGetField) GetField = nullptr;
  decltype(&::TIFFGetFieldDefaulted) GetFieldDefaulted = nullptr;
  decltype(&::TIFFSetField) SetField = nullptr;
  decltype(&::TIFFIsTiled) IsTiled = nullptr;
  decltype(&::TIFFScanlineSize64) ScanlineSize64 = nullptr;
  decltype(&::TIFFReadScanline) ReadScanline = nullptr;
  decltype(&::TIFFWriteScanline) WriteScanline = nullptr;
  decltype(&::TIFFDefaultStripSize) DefaultStripSize = nullptr;
  std::string error;  // why loading failed, empty if it worked
};

// The loaded API (once per process, thread-safe); throws ImageFileError naming `path` if
// libtiff cannot be loaded.
const TiffApi& Tiff(const std::string& path) {
  static const LazyLibrary lib(BIFURC_LIBTIFF_SONAME);
  static const TiffApi api = [] {
    TiffApi a;
    lib.Bind(&a.OpenOptionsAlloc, "TIFFOpenOptionsAlloc");
    lib.Bind(&a.OpenOptionsFree, "TIFFOpenOptionsFree");
    lib.Bind(&a.OpenOptionsSetErrorHandlerExtR, "TIFFOpenOptionsSetErrorHandlerExtR");
    lib.Bind(&a.OpenOptionsSetWarningHandlerExtR, "TIFFOpenOptionsSetWarningHandlerExtR");
    lib.Bind(&a.OpenExt, "TIFFOpenExt");
    lib.Bind(&a.Close, "TIFFClose");
    lib.Bind(&a.Flush, "TIFFFlush");
    lib.Bind(&a.GetField, "TIFFGetField");
    lib.Bind(&a.GetFieldDefaulted, "TIFFGetFieldDefaulted");
    lib.Bind(&a.SetField, "TIFFSetField");
    lib.Bind(&a.IsTiled, "TIFFIsTiled");
    lib.Bind(&a.ScanlineSize64, "TIFFScanlineSize64");
    lib.Bind(&a.ReadScanline, "TIFFReadScanline");
    lib.Bind(&a.WriteScanline, "TIFFWriteScanline");
    lib.Bind(&a.DefaultStripSize, "TIFFDefaultStripSize");
    a.error = lib.error();
    return a;
  }();
  if (!api.error.empty())
    throw ImageFileError(path, "cannot load libtiff (" BIFURC_LIBTIFF_SONAME "): " + api.error);
  return api;
}

// libtiff's per-file error and warning callbacks: keep the first error message.
int TiffError(TIFF*, void* user_data, const char* module, const char* format, va_list args) {
  auto* message = static_cast<std::string*>(user_data);
  if (message->empty()) {
    char buf[256];
    std::vsnprintf(buf, sizeof(buf), format, args);
    *message = buf;
  }
  return 1;  // handled: libtiff prints nothing
}
int TiffWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

// A TIFF handle opened with the callbacks above, closed on every path.
class TiffFile {
 public:
  TiffFile(const std::string& path, const char* mode) : api_(Tiff(path)) {
    TIFFOpenOptions* options = api_.OpenOptionsAlloc();
    api_.OpenOptionsSetErrorHandlerExtR(options, TiffError, &message_);
    api_.OpenOptionsSetWarningHandlerExtR(options, TiffWarning, nullptr);
    tiff_ = api_.OpenExt(path.c_str(), mode, options);
    api_.OpenOptionsFree(options);
  }
  ~TiffFile() {
    if (tiff_ != nullptr) api_.Close(tiff_);
  }
  TiffFile(const TiffFile&) = delete;
  TiffFile& operator=(const TiffFile&) = delete;
  TIFF* get() const { return tiff_; }
  const TiffApi& api() const { return api_; }
  /// Flushes and closes; false if that failed.
  bool Close() {
    const bool ok = api_.Flush(tiff_) == 1;
    api_.Close(tiff_);
    tiff_ = nullptr;
    return ok;
  }
  std::string Reason(const char* what) const {
    return message_.empty() ? std::string(what) : std::string(what) + " (libtiff: " + message_ + ")";
  }

 private:
  const TiffApi& api_;
  TIFF* tiff_ = nullptr;
  std::string message_;
};

}  // namespace

cv::Mat ReadPng(const std::string& path) {
  cv::Mat image;
  ReadPngInto(path, &image);
  return image;
}

void ReadPngInto(const std::string& path, cv::Mat* image) {
  // The whole file (masks and images are small), once its first 8 bytes said PNG: a path to
  // something else (a video, a device that never ends) is refused before it is read.
  std::vector<uint8_t> bytes(8);
  {
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (file == nullptr) throw ImageFileError(path, OpenFailure("cannot open"));
    const size_t head = std::fread(bytes.data(), 1, bytes.size(), file.get());
    if (std::ferror(file.get())) throw ImageFileError(path, OpenFailure("cannot read"));
    if (head < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) throw ImageFileError(path, "not a PNG file");
    uint8_t buf[1 << 16];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof(buf), file.get())) > 0) bytes.insert(bytes.end(), buf, buf + n);
    if (std::ferror(file.get())) throw ImageFileError(path, OpenFailure("cannot read"));
  }
  if (DecodeGrayPngDirect(bytes.data(), bytes.size(), image)) return;

  // Everything else: libpng.
  PngFile f;
  f.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &f, PngError, PngWarning);
  BIFURC_CHECK(f.png != nullptr);
  f.info = png_create_info_struct(f.png);
  BIFURC_CHECK(f.info != nullptr);
  MemoryReader m{bytes.data(), bytes.size(), 8};
  png_set_sig_bytes(f.png, 8);
  std::vector<png_bytep> rows;
  if (!DecodePng(&f, &m, image, &rows))
    throw ImageFileError(path, !f.too_large.empty() ? f.too_large
                                                    : std::string("corrupt PNG (libpng: ") + f.message + ")");
}

void WritePng(const std::string& path, const cv::Mat& image, const PngWriteOptions& options) {
  BIFURC_CHECK_MSG(!image.empty(), "WritePng: empty image for " << path);
  BIFURC_CHECK_MSG(image.depth() == CV_8U || image.depth() == CV_16U,
                   "WritePng: depth must be CV_8U or CV_16U (" << path << ")");
  BIFURC_CHECK_MSG(image.channels() == 1 || image.channels() == 3 || image.channels() == 4,
                   "WritePng: 1, 3 or 4 channels (" << path << ")");
  BIFURC_CHECK_MSG(options.compression_level >= 0 && options.compression_level <= 9,
                   "WritePng: compression level " << options.compression_level);
  PngFile f;
  f.writing = true;
  f.file = std::fopen(path.c_str(), "wb");
  if (f.file == nullptr) throw ImageFileError(path, OpenFailure("cannot write"));
  f.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &f, PngError, PngWarning);
  BIFURC_CHECK(f.png != nullptr);
  f.info = png_create_info_struct(f.png);
  BIFURC_CHECK(f.info != nullptr);
  std::vector<png_bytep> rows;
  const bool encoded = EncodePng(&f, image, options, &rows);
  // libpng's "Write Error" is a failed fwrite: say why (a full disk: ENOSPC).
  const int encode_errno = errno;
  const bool io_error = std::ferror(f.file) != 0;
  const bool flushed = std::fflush(f.file) == 0 && !std::ferror(f.file);
  if (!encoded || !flushed) {
    if (io_error) errno = encode_errno;
    const std::string reason = encoded || io_error
                                   ? OpenFailure("write failed")
                                   : std::string("write failed (libpng: ") + f.message + ")";
    std::fclose(f.file);
    f.file = nullptr;
    std::remove(path.c_str());
    throw ImageFileError(path, reason);
  }
  const int closed = std::fclose(f.file);
  f.file = nullptr;
  if (closed != 0) throw ImageFileError(path, OpenFailure("write failed"));
}

cv::Mat ReadFloatTiff(const std::string& path) {
  {
    FILE* probe = std::fopen(path.c_str(), "rb");
    if (probe == nullptr) throw ImageFileError(path, OpenFailure("cannot open"));
    std::fclose(probe);
  }
  TiffFile t(path, "r");
  if (t.get() == nullptr) throw ImageFileError(path, t.Reason("not a TIFF file"));
  TIFF* tif = t.get();
  const TiffApi& api = t.api();
  uint32_t width = 0, height = 0;
  uint16_t bits = 0, samples = 1, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
  api.GetField(tif, TIFFTAG_IMAGEWIDTH, &width);
  api.GetField(tif, TIFFTAG_IMAGELENGTH, &height);
  api.GetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &bits);
  api.GetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &samples);
  api.GetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &format);
  api.GetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
  if (api.IsTiled(tif)) throw ImageFileError(path, "tiled TIFF is not supported (strips only)");
  if (samples != 1 || bits != 32 || format != SAMPLEFORMAT_IEEEFP)
    throw ImageFileError(path, "must be a single-channel 32-bit float TIFF (got " +
                                   std::to_string(samples) + " channels of " +
                                   std::to_string(bits) + " bits, sample format " +
                                   std::to_string(format) + ")");
  if (width == 0 || height == 0 || width > (1u << 16) || height > (1u << 16))
    throw ImageFileError(path, "image size " + std::to_string(width) + "x" +
                                   std::to_string(height) + " out of range");
  {
    const double bytes = 4.0 * width * height;
    std::error_code error;
    const uintmax_t size = std::filesystem::file_size(path, error);
    if (!FitsTheFile(bytes, error ? 0.0 : static_cast<double>(size))) throw ImageFileError(path, TooLargeReason(width, height, bytes));
  }
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), CV_32FC1);
  if (api.ScanlineSize64(tif) != uint64_t{width} * 4)
    throw ImageFileError(path, t.Reason("unexpected scanline size"));
  for (uint32_t r = 0; r < height; ++r)
    if (api.ReadScanline(tif, image.ptr<float>(static_cast<int>(r)), r, 0) != 1)
      throw ImageFileError(path, t.Reason("corrupt TIFF"));
  return image;
}

void WriteFloatTiff(const std::string& path, const cv::Mat& image) {
  BIFURC_CHECK_MSG(!image.empty() && image.type() == CV_32FC1,
                   "WriteFloatTiff: needs a non-empty CV_32FC1 image (" << path << ")");
  TiffFile t(path, "w");
  if (t.get() == nullptr) throw ImageFileError(path, t.Reason("cannot write"));
  TIFF* tif = t.get();
  const TiffApi& api = t.api();
  api.SetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(image.cols));
  api.SetField(tif, TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(image.rows));
  api.SetField(tif, TIFFTAG_BITSPERSAMPLE, 32);
  api.SetField(tif, TIFFTAG_SAMPLESPERPIXEL, 1);
  api.SetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_IEEEFP);
  api.SetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  api.SetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  api.SetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
  api.SetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_FLOATINGPOINT);
  api.SetField(tif, TIFFTAG_ROWSPERSTRIP, api.DefaultStripSize(tif, 0));
  // libtiff's predictor works in place: write from a copy of each row.
  std::vector<float> row(image.cols);
  for (int r = 0; r < image.rows; ++r) {
    std::memcpy(row.data(), image.ptr<float>(r), row.size() * sizeof(float));
    if (api.WriteScanline(tif, row.data(), static_cast<uint32_t>(r), 0) != 1) {
      const std::string reason = t.Reason("write failed");
      t.Close();
      std::remove(path.c_str());
      throw ImageFileError(path, reason);
    }
  }
  if (!t.Close()) {
    std::remove(path.c_str());
    throw ImageFileError(path, "write failed");
  }
}

std::vector<cv::Mat> ImageSlab(size_t n, int rows, int cols, int type) {
  std::vector<cv::Mat> out;
  if (n == 0) return out;
  const cv::Mat block(static_cast<int>(n) * rows, cols, type);
  // Megabytes written once, frame by frame (the system's default THP mode is "madvise").
  const size_t bytes = block.total() * block.elemSize();
  if (bytes >= (size_t{4} << 20)) AdviseHugePages(block.data, bytes);
  out.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    cv::Mat image = block.rowRange(static_cast<int>(k) * rows, static_cast<int>(k + 1) * rows);
    // A whole image, not a region of the block: OpenCV's filters read the pixels around a
    // region (locateROI) as its border, which would mix neighbouring frames into each other.
    // The block stays shared through the reference count (u), whose own pointer frees it.
    image.datastart = image.data;
    image.dataend = image.datalimit = image.data + image.total() * image.elemSize();
    out.push_back(image);
  }
  return out;
}

void AdviseHugePages(void* data, size_t bytes) {
#ifdef MADV_HUGEPAGE
  const uintptr_t page = 4096;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + page - 1) & ~(page - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(page - 1);
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

bool IsImageSlab(const std::vector<cv::Mat>& images) {
  if (images.empty()) return false;
  const cv::Mat& first = images.front();
  const size_t bytes = first.total() * first.elemSize();
  for (size_t k = 0; k < images.size(); ++k) {
    const cv::Mat& m = images[k];
    if (m.type() != first.type() || m.size() != first.size() || !m.isContinuous() || m.dims != 2) return false;
    if (m.data != first.data + k * bytes || m.u != first.u) return false;
  }
  return true;
}

}  // namespace bifurc
