// Tests of pipeline/core/image_io.h. The independent reference is OpenCV's imgcodecs (linked by this
// test only, never by bifurc): every file written here is read back by ReadPng/ReadFloatTiff
// and by cv::imread, and both must give the original pixels. Files for the cases the writer
// does not produce (each PNG filter type, interlacing, palette, low bit depths) are written
// with libpng directly, so that both of ReadPng's paths (direct and libpng) are exercised.
#include "pipeline/core/image_io.h"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

namespace bifurc {
namespace {

namespace fs = std::filesystem;

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bifurc_image_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// Identical type, size and bytes (NaN-safe for floats).
::testing::AssertionResult SameImage(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != b.type() || a.size() != b.size())
    return ::testing::AssertionFailure() << "type/size " << a.type() << " " << a.size() << " vs "
                                         << b.type() << " " << b.size();
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0)
      return ::testing::AssertionFailure() << "row " << r << " differs";
  return ::testing::AssertionSuccess();
}

// Images with structure (runs, edges, gradients) and noise, so that every filter matters.
cv::Mat TestImage(int rows, int cols, int type, uint64_t seed) {
  std::mt19937_64 rng(seed);
  cv::Mat m(rows, cols, type);
  const int channels = m.channels();
  const bool wide = m.depth() == CV_16U;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols * channels; ++c) {
      const uint32_t noise = static_cast<uint32_t>(rng());
      uint32_t v;
      switch ((r / 7 + c / 11) % 4) {
        case 0: v = 0; break;                        // background
        case 1: v = (r * 37 + c * 11) & 0xffff; break;  // gradient
        case 2: v = noise & 0xffff; break;           // noise
        default: v = 3 + (noise & 1); break;         // labels
      }
      if (wide) {
        m.ptr<uint16_t>(r)[c] = static_cast<uint16_t>(v);
      } else {
        m.ptr<uint8_t>(r)[c] = static_cast<uint8_t>(v);
      }
    }
  }
  return m;
}

// Writes a grayscale PNG with libpng itself: a chosen filter, bit depth (1..16, samples taken
// from the low bits of `image`), optional interlacing. Returns false on a libpng error.
bool WriteWithLibpng(const std::string& path, const cv::Mat& image, int bit_depth, int filters,
                     bool interlace) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, image.cols, image.rows, bit_depth, PNG_COLOR_TYPE_GRAY,
               interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filters);
  png_write_info(png, info);
  if (bit_depth < 8) png_set_packing(png);
  if (bit_depth == 16) png_set_swap(png);
  const int passes = interlace ? png_set_interlace_handling(png) : 1;
  for (int pass = 0; pass < passes; ++pass)
    for (int r = 0; r < image.rows; ++r) png_write_row(png, const_cast<png_bytep>(image.ptr<png_byte>(r)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0;
}

// Writes a 4 x 3 palette (with or without tRNS) or grayscale + alpha PNG with libpng.
void WriteIndexedOrGrayAlpha(const std::string& path, bool palette, bool trns) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, 4, 3, 8, palette ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_GRAY_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_color colours[3] = {{10, 20, 30}, {40, 50, 60}, {70, 80, 90}};
  png_byte alpha[3] = {255, 0, 128};
  if (palette) png_set_PLTE(png, info, colours, 3);
  if (trns) png_set_tRNS(png, info, alpha, 3, nullptr);
  png_write_info(png, info);
  png_byte row[8] = {0, 1, 2, 0, 1, 2, 2, 1};
  for (int r = 0; r < 3; ++r) png_write_row(png, row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

std::string ReadErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ImageFileError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST_F(ImageIo, GrayPngRoundTripsAndMatchesOpenCv) {
  int files = 0;
  for (const int type : {CV_8UC1, CV_16UC1}) {
    for (const cv::Size size : {cv::Size(1, 1), cv::Size(37, 23), cv::Size(256, 256), cv::Size(3, 400)}) {
      for (const int level : {0, 1, 3, 9}) {
        const cv::Mat image = TestImage(size.height, size.width, type, 7 + files);
        const std::string path = Path("g" + std::to_string(files++) + ".png");
        WritePng(path, image, PngWriteOptions{level});
        EXPECT_TRUE(SameImage(ReadPng(path), image)) << path;
        EXPECT_TRUE(SameImage(cv::imread(path, cv::IMREAD_UNCHANGED), image)) << path;
      }
    }
  }
  EXPECT_EQ(files, 32);
}

TEST_F(ImageIo, EveryFilterTypeBitDepthAndInterlacingDecodesLikeOpenCv) {
  const std::pair<int, const char*> filters[] = {
      {PNG_FILTER_NONE, "none"}, {PNG_FILTER_SUB, "sub"},     {PNG_FILTER_UP, "up"},
      {PNG_FILTER_AVG, "avg"},   {PNG_FILTER_PAETH, "paeth"}, {PNG_ALL_FILTERS, "adaptive"}};
  for (const int bit_depth : {1, 2, 4, 8, 16})
    for (const auto& [filter, name] : filters)
      for (const bool interlace : {false, true}) {
        // Samples in range for the bit depth.
        cv::Mat image = TestImage(41, 53, bit_depth == 16 ? CV_16UC1 : CV_8UC1, bit_depth * 10 + filter);
        if (bit_depth < 8) image &= (1 << bit_depth) - 1;
        const std::string path = Path(std::to_string(bit_depth) + name + (interlace ? "i" : "") + ".png");
        ASSERT_TRUE(WriteWithLibpng(path, image, bit_depth, filter, interlace)) << path;
        const cv::Mat reference = cv::imread(path, cv::IMREAD_UNCHANGED);
        EXPECT_TRUE(SameImage(ReadPng(path), reference)) << path;
        // 8 and 16 bits are returned as stored, 1..4-bit samples scaled to 0..255.
        const cv::Mat expected = bit_depth >= 8 ? image : image * (255 / ((1 << bit_depth) - 1));
        EXPECT_TRUE(SameImage(reference, expected)) << path;
      }
}

TEST_F(ImageIo, ColourPngRoundTripsAndMatchesOpenCv) {
  for (const int type : {CV_8UC3, CV_8UC4, CV_16UC3, CV_16UC4}) {
    const cv::Mat image = TestImage(19, 31, type, type);
    const std::string ours = Path("ours" + std::to_string(type) + ".png");
    const std::string theirs = Path("theirs" + std::to_string(type) + ".png");
    WritePng(ours, image);
    ASSERT_TRUE(cv::imwrite(theirs, image));
    for (const std::string& path : {ours, theirs}) {
      EXPECT_TRUE(SameImage(ReadPng(path), image)) << path;
      EXPECT_TRUE(SameImage(cv::imread(path, cv::IMREAD_UNCHANGED), image)) << path;
    }
  }
}

TEST_F(ImageIo, AFastFigureKeepsThePixelsAndUsesOnlyTheUpFilter) {
  for (const int type : {CV_8UC1, CV_8UC3, CV_16UC1}) {
    const cv::Mat image = TestImage(23, 37, type, type);
    const std::string path = Path("up" + std::to_string(type) + ".png");
    PngWriteOptions options;
    options.fast_figure = true;
    WritePng(path, image, options);
    EXPECT_TRUE(SameImage(ReadPng(path), image)) << path;
    EXPECT_TRUE(SameImage(cv::imread(path, cv::IMREAD_UNCHANGED), image)) << path;
    // Every row's filter byte (the first byte of each row of the inflated IDAT stream) is 2
    // (up), read back through zlib independently of libpng.
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string idat;
    for (size_t at = 8; at + 8 <= bytes.size();) {
      const uint32_t length = (static_cast<uint8_t>(bytes[at]) << 24) | (static_cast<uint8_t>(bytes[at + 1]) << 16) |
                              (static_cast<uint8_t>(bytes[at + 2]) << 8) | static_cast<uint8_t>(bytes[at + 3]);
      if (bytes.compare(at + 4, 4, "IDAT") == 0) idat += bytes.substr(at + 8, length);
      at += 12 + length;
    }
    const size_t row_bytes = 1 + static_cast<size_t>(image.cols) * image.elemSize();
    std::vector<unsigned char> raw(row_bytes * image.rows);
    uLongf raw_size = raw.size();
    ASSERT_EQ(uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()), Z_OK);
    ASSERT_EQ(raw_size, raw.size());
    for (int r = 0; r < image.rows; ++r) EXPECT_EQ(raw[r * row_bytes], 2) << path << " row " << r;
  }
}

TEST_F(ImageIo, PaletteAndGrayAlphaPngDecodeLikeOpenCv) {
  WriteIndexedOrGrayAlpha(Path("palette.png"), true, false);
  WriteIndexedOrGrayAlpha(Path("palette_trns.png"), true, true);
  WriteIndexedOrGrayAlpha(Path("gray_alpha.png"), false, false);
  const std::pair<const char*, int> cases[] = {
      {"palette.png", CV_8UC3}, {"palette_trns.png", CV_8UC4}, {"gray_alpha.png", CV_8UC4}};
  for (const auto& [name, type] : cases) {
    const cv::Mat ours = ReadPng(Path(name));
    EXPECT_EQ(ours.type(), type) << name;
    EXPECT_TRUE(SameImage(ours, cv::imread(Path(name), cv::IMREAD_UNCHANGED))) << name;
  }
  // Palette entry 1 is (40, 50, 60) RGB: BGR in the image.
  EXPECT_EQ(ReadPng(Path("palette.png")).at<cv::Vec3b>(0, 1), cv::Vec3b(60, 50, 40));
}

TEST_F(ImageIo, ReadIntoARowRangeOfALargerImageKeepsItsBuffer) {
  const cv::Mat a = TestImage(16, 20, CV_16UC1, 1), b = TestImage(16, 20, CV_8UC1, 2);
  WritePng(Path("a.png"), a);
  WritePng(Path("b.png"), b);
  cv::Mat block(48, 20, CV_16UC1, cv::Scalar(9));
  cv::Mat middle = block.rowRange(16, 32);
  const uint8_t* data = middle.data;
  ReadPngInto(Path("a.png"), &middle);
  EXPECT_EQ(middle.data, data);
  EXPECT_TRUE(SameImage(block.rowRange(16, 32), a));
  EXPECT_EQ(cv::countNonZero(block.rowRange(0, 16) != 9), 0);
  EXPECT_EQ(cv::countNonZero(block.rowRange(32, 48) != 9), 0);
  // Another type: a new buffer, the block untouched.
  ReadPngInto(Path("b.png"), &middle);
  EXPECT_NE(middle.data, data);
  EXPECT_TRUE(SameImage(middle, b));
  EXPECT_TRUE(SameImage(block.rowRange(16, 32), a));
}

TEST_F(ImageIo, PngErrorsNameTheFileAndTheReason) {
  const cv::Mat image = TestImage(64, 64, CV_16UC1, 3);
  WritePng(Path("good.png"), image);
  const std::string good = Bytes(Path("good.png"));
  EXPECT_EQ(ReadErrorOf([&] { ReadPng(Path("missing.png")); }),
            Path("missing.png") + ": cannot open (No such file or directory)");
  WriteBytes(Path("text.png"), "not a png");
  EXPECT_EQ(ReadErrorOf([&] { ReadPng(Path("text.png")); }), Path("text.png") + ": not a PNG file");
  WriteBytes(Path("empty.png"), "");
  EXPECT_EQ(ReadErrorOf([&] { ReadPng(Path("empty.png")); }), Path("empty.png") + ": not a PNG file");
  // A file that never ends is refused by its first bytes, not read until memory runs out (a
  // mask path in frames.csv may name anything).
  EXPECT_EQ(ReadErrorOf([&] { ReadPng("/dev/zero"); }), "/dev/zero: not a PNG file");
  // Truncated after the header, and a flipped byte inside the image data (IDAT CRC): libpng's
  // verdict, as OpenCV's (which returns an empty image).
  WriteBytes(Path("short.png"), good.substr(0, good.size() / 2));
  WriteBytes(Path("flipped.png"), good);
  {
    std::string bad = good;
    const size_t idat = bad.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    bad[idat + 20] = static_cast<char>(bad[idat + 20] ^ 0x55);
    WriteBytes(Path("flipped.png"), bad);
  }
  for (const char* name : {"short.png", "flipped.png"}) {
    const std::string e = ReadErrorOf([&] { ReadPng(Path(name)); });
    EXPECT_EQ(e.rfind(Path(name) + ": corrupt PNG (libpng: ", 0), 0u) << e;
    EXPECT_TRUE(cv::imread(Path(name), cv::IMREAD_UNCHANGED).empty()) << name;
  }
  // A directory, and writing into a missing folder.
  EXPECT_EQ(ReadErrorOf([&] { ReadPng(dir_.string()); }).rfind(dir_.string() + ": ", 0), 0u);
  EXPECT_EQ(ReadErrorOf([&] { WritePng(Path("no/such/dir.png"), image); }),
            Path("no/such/dir.png") + ": cannot write (No such file or directory)");
}

TEST_F(ImageIo, FloatTiffRoundTripsAndMatchesOpenCv) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(-1e6f, 1e6f);
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(64, 1000), cv::Size(33, 17)}) {
    cv::Mat image(size, CV_32FC1);
    for (int r = 0; r < image.rows; ++r)
      for (int c = 0; c < image.cols; ++c) image.at<float>(r, c) = (r + c) % 5 == 0 ? 0.f : u(rng);
    image.at<float>(0, 0) = 1e-38f;  // subnormal-adjacent, exact bits must survive
    const std::string path = Path("f" + std::to_string(size.width) + ".tiff");
    WriteFloatTiff(path, image);
    EXPECT_TRUE(SameImage(ReadFloatTiff(path), image)) << path;
    EXPECT_TRUE(SameImage(cv::imread(path, cv::IMREAD_UNCHANGED), image)) << path;
  }
  // A float TIFF written by OpenCV reads the same.
  cv::Mat image(12, 9, CV_32FC1);
  cv::randu(image, -5, 5);
  ASSERT_TRUE(cv::imwrite(Path("opencv.tiff"), image));
  EXPECT_TRUE(SameImage(ReadFloatTiff(Path("opencv.tiff")), image));
}

TEST_F(ImageIo, TiffErrorsNameTheFileAndTheReason) {
  EXPECT_EQ(ReadErrorOf([&] { ReadFloatTiff(Path("missing.tiff")); }),
            Path("missing.tiff") + ": cannot open (No such file or directory)");
  WritePng(Path("image.png"), TestImage(4, 4, CV_8UC1, 1));
  EXPECT_EQ(ReadErrorOf([&] { ReadFloatTiff(Path("image.png")); }).rfind(Path("image.png") + ": not a TIFF file", 0), 0u);
  ASSERT_TRUE(cv::imwrite(Path("u8.tiff"), TestImage(4, 4, CV_8UC1, 1)));
  EXPECT_EQ(ReadErrorOf([&] { ReadFloatTiff(Path("u8.tiff")); }),
            Path("u8.tiff") + ": must be a single-channel 32-bit float TIFF (got 1 channels of 8 "
                              "bits, sample format 1)");
  cv::Mat image(40, 40, CV_32FC1);
  cv::randu(image, 0, 1);
  WriteFloatTiff(Path("good.tiff"), image);
  const std::string good = Bytes(Path("good.tiff"));
  WriteBytes(Path("short.tiff"), good.substr(0, good.size() / 2));
  const std::string e = ReadErrorOf([&] { ReadFloatTiff(Path("short.tiff")); });
  EXPECT_EQ(e.rfind(Path("short.tiff") + ": ", 0), 0u) << e;
  EXPECT_NE(e, "<no error>");
  // A small file claiming a huge image is refused before anything is allocated (the float_tiff
  // fuzz target: 201 bytes claiming 65288 x 63488 floats). libtiff writes the IFD little-endian
  // here: patch the width and height entries (tags 256 and 257, SHORT or LONG).
  cv::Mat small(4, 4, CV_32FC1, cv::Scalar(0.5f));
  WriteFloatTiff(Path("small.tiff"), small);
  std::string bytes = Bytes(Path("small.tiff"));
  ASSERT_EQ(bytes.substr(0, 2), "II");
  uint32_t ifd = 0;
  std::memcpy(&ifd, bytes.data() + 4, 4);
  uint16_t entries = 0;
  std::memcpy(&entries, bytes.data() + ifd, 2);
  int patched = 0;
  for (uint16_t i = 0; i < entries; ++i) {
    char* entry = &bytes[ifd + 2 + 12 * i];
    uint16_t tag = 0, type = 0;
    std::memcpy(&tag, entry, 2);
    std::memcpy(&type, entry + 2, 2);
    if (tag != 256 && tag != 257) continue;
    const uint32_t value = tag == 256 ? 60000 : 50000;
    if (type == 3) {
      const uint16_t v16 = static_cast<uint16_t>(value);
      std::memcpy(entry + 8, &v16, 2);
    } else {
      std::memcpy(entry + 8, &value, 4);
    }
    ++patched;
  }
  ASSERT_EQ(patched, 2);
  WriteBytes(Path("huge.tiff"), bytes);
  EXPECT_EQ(ReadErrorOf([&] { ReadFloatTiff(Path("huge.tiff")); }),
            Path("huge.tiff") + ": image size 60000x50000 needs 12000000000 bytes, more than the file can hold");
}

TEST_F(ImageIo, APngClaimingAHugeImageIsRefusedBeforeItIsAllocated) {
  // A 16-bit RGBA image of 30000 x 30000 (7.2 GB) claimed by a PNG of a few hundred bytes: the
  // IHDR of a real 4 x 4 file with its size and CRC rewritten.
  // A copy of `image`'s PNG whose IHDR claims 30000 x 30000 (size and CRC rewritten).
  auto huge_copy = [&](const cv::Mat& image, const std::string& name) {
    WritePng(Path("small_" + name), image);
    std::string bytes = Bytes(Path("small_" + name));
    EXPECT_EQ(bytes.substr(12, 4), "IHDR");
    auto put32 = [&](size_t at, uint32_t v) {
      for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xff);
    };
    put32(16, 30000);
    put32(20, 30000);
    put32(29, static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17)));
    WriteBytes(Path(name), bytes);
    return Path(name);
  };
  const std::string rgba = huge_copy(TestImage(4, 4, CV_16UC4, 3), "huge.png");
  EXPECT_EQ(ReadErrorOf([&] { ReadPng(rgba); }),
            rgba + ": image size 30000x30000 needs 7200000000 bytes, more than the file can hold");
  // The direct grayscale path too (it falls back to libpng, which says why).
  const std::string gray = huge_copy(TestImage(4, 4, CV_16UC1, 4), "huge_gray.png");
  EXPECT_EQ(ReadErrorOf([&] { ReadPng(gray); }),
            gray + ": image size 30000x30000 needs 1800000000 bytes, more than the file can hold");
}

}  // namespace
}  // namespace bifurc

namespace bifurc {
namespace {

// A slab's images are whole images to OpenCV: a blur of one equals the blur of a lone copy
// (no pixel of the frames beside it is read as its border), and they share one block.
TEST(ImageSlab, ImagesAreWholeAndShareOneBlock) {
  std::vector<cv::Mat> slab = ImageSlab(3, 8, 10, CV_8UC1);
  for (int k = 0; k < 3; ++k) slab[k].setTo(cv::Scalar(k == 1 ? 0 : 200));
  ASSERT_TRUE(IsImageSlab(slab));
  EXPECT_EQ(slab[1].data, slab[0].data + 80);
  cv::Size whole;
  cv::Point offset;
  slab[1].locateROI(whole, offset);
  EXPECT_EQ(whole, cv::Size(10, 8));
  EXPECT_EQ(offset, cv::Point(0, 0));
  cv::Mat in_slab, alone;
  cv::GaussianBlur(slab[1], in_slab, cv::Size(5, 5), 0);
  cv::GaussianBlur(slab[1].clone(), alone, cv::Size(5, 5), 0);
  EXPECT_EQ(cv::countNonZero(in_slab != alone), 0);
  EXPECT_EQ(cv::countNonZero(in_slab), 0);
  // Copies keep the block alive; a clone is not part of it.
  cv::Mat kept = slab[2];
  slab.clear();
  EXPECT_EQ(kept.at<uint8_t>(7, 9), 200);
  std::vector<cv::Mat> mixed = ImageSlab(2, 4, 4, CV_16UC1);
  mixed[1] = mixed[1].clone();
  EXPECT_FALSE(IsImageSlab(mixed));
  EXPECT_FALSE(IsImageSlab({}));
}

}  // namespace
}  // namespace bifurc
