#include "pipeline/formats/containers.h"

#include <NrrdIO.h>
#include <metaImage.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>
#include <unistd.h>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"

#ifdef BIFURC_SANITIZE_BUILD
// NrrdIO (ITK 5.2) leaks on two error paths, inside the library (found by the seq_nrrd fuzz
// target): its gzip stream when reading compressed data fails (24 KB per failed read), and an
// airArray when a header field such as `labels` is malformed (110 bytes). Weak, so that a
// program also linking sim/robot/scan_renderer.cc keeps that file's (no program links both).
extern "C" __attribute__((weak)) const char* __lsan_default_suppressions() {
  return "leak:itk__nrrdGzOpen\nleak:itk_airArrayNew\nleak:itk_airArrayLenSet\n";
}
#endif

namespace bifurc::formats {

namespace fs = std::filesystem;

namespace {

// MetaIO reports problems on std::cerr; this captures them for the one-line error.
class CaptureCerr {
 public:
  CaptureCerr() : old_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~CaptureCerr() { std::cerr.rdbuf(old_); }
  std::string Text() const {
    std::string t = buffer_.str();
    for (char& c : t)
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    while (!t.empty() && t.back() == ' ') t.pop_back();
    return Printable(t, 160);
  }

 private:
  std::ostringstream buffer_;
  std::streambuf* old_;
};

std::string DimText(const std::vector<int>& dims) {
  std::string s;
  for (int d : dims) s += (s.empty() ? "" : " ") + std::to_string(d);
  return s;
}

// The header of a MetaImage file up to and including the ElementDataFile line (which ends
// it), and its length in bytes. Checks line lengths before MetaIO parses anything.
struct MetaHeaderText {
  std::string text;
  size_t bytes = 0;
  bool complete = false;  // an ElementDataFile line was found
};

MetaHeaderText ScanMetaHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  MetaHeaderText h;
  std::string line;
  int number = 0;
  std::set<std::string> names;
  while (std::getline(in, line)) {
    ++number;
    const size_t raw_size = line.size();
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF
    for (unsigned char c : line)
      if ((c < 0x20 && c != '\t') || c == 0x7f)
        throw InputError(path + ":" + std::to_string(number) + ": control character \\x" +
                         std::string(1, "0123456789abcdef"[c >> 4]) + std::string(1, "0123456789abcdef"[c & 15]) +
                         " in the header");
    if (line.size() > 10000)
      throw InputError(path + ":" + std::to_string(number) + ": header line of " + std::to_string(line.size()) +
                       " characters (at most 10000)");
    // Every line is `Name = Value` with a name MetaIO can hold: it copies names into 255-byte
    // buffers unchecked (a longer one aborted the process; found by the plus_sequence fuzz target).
    const size_t eq = line.find('=');
    if (line.find_first_not_of(" \t") != std::string::npos && (eq == std::string::npos || eq > 200))
      throw InputError(path + ":" + std::to_string(number) + ": not a 'Name = Value' line with a name of at most 200 characters");
    // A repeated field: MetaIO keeps the last, a reader of the text the first. Neither is right.
    if (eq != std::string::npos) {
      std::string name = line.substr(0, eq);
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (!name.empty() && !names.insert(name).second)
        throw InputError(path + ":" + std::to_string(number) + ": " + Printable(name) + ": repeated field");
    }
    h.text += line + "\n";
    h.bytes += raw_size + (in.eof() ? 0 : 1);
    size_t i = line.find_first_not_of(" \t");
    if (i != std::string::npos && line.compare(i, 15, "ElementDataFile") == 0) {
      h.complete = true;
      break;
    }
    if (h.bytes > (64u << 20))
      throw InputError(path + ": no ElementDataFile field in the first 64 MiB (not a MetaImage header)");
  }
  if (number == 0) throw InputError(path + ": empty file (not a MetaImage)");
  return h;
}

// The value of `name = value` in a MetaImage header text (empty when absent).
std::string HeaderValue(const std::string& header, const std::string& name) {
  std::istringstream is(header);
  std::string line;
  while (std::getline(is, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    std::string key = line.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (key != name) continue;
    std::string v = line.substr(eq + 1);
    v.erase(0, v.find_first_not_of(" \t"));
    const size_t end = v.find_last_not_of(" \t\r");
    return end == std::string::npos ? std::string() : v.substr(0, end + 1);
  }
  return "";
}

std::string BiffMessage() {
  char* err = biffGetDone(NRRD);
  std::string m = err ? err : "unknown NrrdIO error";
  std::free(err);
  // biff nests "[nrrd] outer: trouble\n[nrrd] inner: the reason"; the innermost lines say why.
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < m.size()) {
    size_t end = m.find('\n', start);
    if (end == std::string::npos) end = m.size();
    std::string line = m.substr(start, end - start);
    if (line.rfind("[nrrd] ", 0) == 0) line = line.substr(7);
    while (!line.empty() && (line.back() == ':' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) lines.push_back(line);
    start = end + 1;
  }
  std::string why;
  for (size_t i = lines.size() >= 2 ? lines.size() - 2 : 0; i < lines.size(); ++i)
    why += (why.empty() ? "" : ": ") + lines[i];
  for (char& c : why)
    if (c == '\t') c = ' ';
  return Printable(why.empty() ? m : why, 240);
}

struct NrrdDeleter {
  void operator()(Nrrd* n) const { nrrdNuke(n); }
};
struct NrrdNixer {
  void operator()(Nrrd* n) const { nrrdNix(n); }
};
struct IoStateDeleter {
  void operator()(NrrdIoState* s) const { nrrdIoStateNix(s); }
};

// A temporary name beside `path` with the same extension (the libraries choose the layout by
// it): DIR/.NAME.tmpPID.EXT.
std::string TempPath(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / ("." + p.stem().string() + ".tmp" + std::to_string(static_cast<long>(::getpid())) +
                             p.extension().string()))
      .string();
}

void RenameInto(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path + ": cannot write file (rename failed)");
  }
}

}  // namespace

std::string ExactText(double value) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

namespace {

// A byte count a header claims, as an integer when it is one a uint64_t holds, else in
// scientific notation (sizes multiplied out can exceed 2^64).
std::string ByteCountText(double bytes) {
  if (bytes >= 0 && bytes < 1.8e19) return std::to_string(static_cast<uint64_t>(bytes));
  std::ostringstream out;
  out << bytes;
  return out.str();
}
// The compressed pixel data of a MetaImage, `present` bytes at `offset` of `data_path`, inflated
// by zlib in bounded steps: InputError unless it is one complete stream of exactly `expected`
// bytes.
void CheckCompressedPixels(const std::string& path, const std::string& data_path, uintmax_t offset,
                           uintmax_t present, uintmax_t expected) {
  std::ifstream in(data_path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  std::vector<unsigned char> packed(static_cast<size_t>(present));
  if (!in.read(reinterpret_cast<char*>(packed.data()), static_cast<std::streamsize>(packed.size())))
    throw InputError(data_path + ": cannot read " + std::to_string(present) + " bytes of compressed pixel data");
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw InputError(path + ": ElementDataFile: zlib could not start");
  z.next_in = packed.data();
  z.avail_in = static_cast<uInt>(packed.size());
  std::vector<unsigned char> chunk(1 << 16);
  uintmax_t out = 0;
  int rc = Z_OK;
  while (rc == Z_OK && out <= expected) {
    z.next_out = chunk.data();
    z.avail_out = static_cast<uInt>(chunk.size());
    rc = inflate(&z, Z_NO_FLUSH);
    out += chunk.size() - z.avail_out;
    if (rc == Z_OK && z.avail_out == chunk.size() && z.avail_in == 0) rc = Z_BUF_ERROR;  // no progress
  }
  const std::string message = z.msg ? std::string(z.msg) : std::string();
  inflateEnd(&z);
  if (rc != Z_STREAM_END || out != expected)
    throw InputError(path + ": ElementDataFile: the compressed pixel data " +
                     (rc == Z_STREAM_END ? "inflates to " + std::to_string(out) + " bytes"
                                         : "is not a complete zlib stream" +
                                               (message.empty() ? std::string() : " (zlib: " + Printable(message) + ")")) +
                     ", DimSize and ElementType need " + std::to_string(expected) + " bytes");
}
}  // namespace

MetaImageFile ReadMetaImage(const std::string& path) {
  std::error_code ec;  // the non-throwing queries: a name the system refuses (too long, say) is bad input too
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a MetaImage file");
  const MetaHeaderText header = ScanMetaHeader(path);
  if (!header.complete) throw InputError(path + ": ElementDataFile: missing (the field that ends a MetaImage header)");
  // What the data must hold, from the header text (one MetaIO pass below reads the pixels and
  // the fields; a second pass for the header alone doubled the time of a long sequence).
  const std::string object = HeaderValue(header.text, "ObjectType");
  if (object != "Image") throw InputError(path + ": ObjectType: must be Image (got " + Printable(object) + ")");
  MetaImageFile f;
  const std::string ndims_text = HeaderValue(header.text, "NDims");
  const int ndims = ndims_text.size() == 1 ? ndims_text[0] - '0' : 0;
  if (ndims < 1 || ndims > 4)
    throw InputError(path + ": NDims: must be 1 to 4 (got " + Printable(ndims_text) + ")");
  {
    const std::string dims = HeaderValue(header.text, "DimSize");
    std::istringstream is(dims);
    std::string tok;
    while (is >> tok) {
      char* end = nullptr;
      const long v = std::strtol(tok.c_str(), &end, 10);
      if (end != tok.c_str() + tok.size() || v < 1 || v > (1 << 24))
        throw InputError(path + ": DimSize: must be " + ndims_text + " positive sizes (got " + Printable(dims) + ")");
      f.dim_size.push_back(static_cast<int>(v));
    }
    if (static_cast<int>(f.dim_size.size()) != ndims)
      throw InputError(path + ": DimSize: must be " + ndims_text + " positive sizes (got " + Printable(dims) + ")");
  }
  const std::string type_name = HeaderValue(header.text, "ElementType");
  if (type_name == "MET_UCHAR") f.element_type = ElementType::kUInt8;
  else if (type_name == "MET_USHORT") f.element_type = ElementType::kUInt16;
  else throw InputError(path + ": ElementType: must be MET_UCHAR or MET_USHORT (got " + Printable(type_name) + ")");
  const std::string channels = HeaderValue(header.text, "ElementNumberOfChannels");
  if (!channels.empty() && channels != "1")
    throw InputError(path + ": ElementNumberOfChannels: must be 1 (got " + Printable(channels) + ")");
  const std::string compressed = HeaderValue(header.text, "CompressedData");
  f.compressed = compressed == "True" || compressed == "true" || compressed == "1";
  // Bytes needed against bytes present (MetaIO does not see a header that claims fewer).
  double expected = ElementBytes(f.element_type);
  for (int d : f.dim_size) expected *= d;
  if (expected > double(1u << 30) * 4)
    throw InputError(path + ": DimSize: " + DimText(f.dim_size) + " is over 4 GiB of pixels");
  const std::string data_file = HeaderValue(header.text, "ElementDataFile");
  std::string data_path = path;
  uintmax_t data_offset = header.bytes;
  if (data_file != "LOCAL" && data_file != "Local" && data_file != "local") {
    data_path = (fs::path(path).parent_path() / data_file).string();
    data_offset = 0;
    if (const FileProblem p = CheckRegularFile(data_path))
      throw InputError(path + ": ElementDataFile: " + Printable(data_file) + ": " + p.reason);
  }
  const uintmax_t file_bytes = fs::file_size(data_path, ec);
  if (ec) throw InputError(data_path + ": cannot read file size");
  const uintmax_t present = file_bytes >= data_offset ? file_bytes - data_offset : 0;
  const std::string need = "DimSize " + DimText(f.dim_size) + " " + type_name + " needs " +
                           std::to_string(static_cast<uintmax_t>(expected));
  if (!f.compressed && present != static_cast<uintmax_t>(expected))
    throw InputError(path + ": ElementDataFile: " + std::to_string(present) + " bytes of pixel data" +
                     (data_offset == 0 ? " in " + data_path : std::string()) + ", " + need);
  if (f.compressed) {
    // zlib expands at most ~1032:1; a header claiming more would only make MetaIO allocate it.
    if (expected > 1100.0 * static_cast<double>(present) + 4096)
      throw InputError(path + ": DimSize: " + DimText(f.dim_size) + " " + type_name + " needs " +
                       std::to_string(static_cast<uintmax_t>(expected)) + " bytes, more than " +
                       std::to_string(present) + " compressed bytes can hold");
    const std::string csize = HeaderValue(header.text, "CompressedDataSize");
    if (!csize.empty() && csize != std::to_string(present))
      throw InputError(path + ": CompressedDataSize: " + Printable(csize) + " but " + std::to_string(present) +
                       " bytes of compressed data follow");
    // ITK 5.2's MetaIO loops for ever in inflate() on some malformed streams (a fuzz finding):
    // the stream must inflate to exactly the pixel bytes here first.
    CheckCompressedPixels(path, data_path, data_offset, present, static_cast<uintmax_t>(expected));
  }
  // Now the pixels.
  MetaImage full;
  {
    CaptureCerr capture;
    if (!full.Read(path.c_str(), true))
      throw InputError(path + ": ElementDataFile: cannot read the pixel data (" + need + " bytes" +
                       (capture.Text().empty() ? std::string() : "; MetaIO: " + capture.Text()) + ")");
  }
  if (full.NDims() != ndims || full.ElementNumberOfChannels() != 1 || full.ElementType() != (f.element_type == ElementType::kUInt8 ? MET_UCHAR : MET_USHORT))
    throw InputError(path + ": NDims / ElementNumberOfChannels / ElementType: MetaIO read them otherwise");
  for (int i = 0; i < ndims; ++i)
    if (full.DimSize(i) != f.dim_size[i])
      throw InputError(path + ": DimSize: MetaIO read " + std::to_string(full.DimSize(i)) + " for axis " + std::to_string(i) +
                       "");
  const size_t bytes = static_cast<size_t>(expected);
  const auto* p = static_cast<const uint8_t*>(full.ElementData());
  if (p == nullptr) throw InputError(path + ": ElementDataFile: no pixel data");
  f.data.assign(p, p + bytes);
  for (int i = 0; i < ndims; ++i) {
    f.element_spacing.push_back(full.ElementSpacing(i));
    f.offset.push_back(full.Offset(i));
  }
  for (int i = 0; i < ndims * ndims; ++i) f.transform_matrix.push_back(full.TransformMatrix()[i]);
  f.anatomical_orientation = full.AnatomicalOrientationAcronym();
  for (int i = 0; i < full.GetNumberOfAdditionalReadFields(); ++i)
    f.fields.emplace_back(full.GetAdditionalReadFieldName(i), full.GetAdditionalReadFieldValue(i));
  return f;
}

// The header is written here, not through MetaIO: MetaIO adds each user field by a linear search
// over those added before, which made writing a sequence quadratic in its frames (measured: 1000
// frames 3 s, 3000 frames 28 s, 10000 frames 504 s; docs/file-formats.md). PLUS writes its
// sequence headers the same way. Reading stays MetaIO's.
void WriteMetaImage(const std::string& path, const MetaImageFile& f) {
  const int ndims = static_cast<int>(f.dim_size.size());
  BIFURC_CHECK(ndims >= 1 && ndims <= 4);
  size_t expected = ElementBytes(f.element_type);
  for (int d : f.dim_size) expected *= static_cast<size_t>(d);
  BIFURC_CHECK(f.data.size() == expected);
  auto list = [](const std::vector<double>& v, size_t n, double fill) {
    std::string s;
    for (size_t i = 0; i < n; ++i) s += (i ? " " : "") + ExactText(i < v.size() ? v[i] : fill);
    return s;
  };
  std::vector<double> identity(ndims * ndims, 0.0);
  for (int i = 0; i < ndims; ++i) identity[i * ndims + i] = 1;
  // The pixels: raw, or one zlib stream (what MetaIO and PLUS read as CompressedData).
  std::string body;
  if (f.compressed) {
    uLongf size = compressBound(static_cast<uLong>(f.data.size()));
    body.resize(size);
    if (compress2(reinterpret_cast<Bytef*>(&body[0]), &size, f.data.data(), static_cast<uLong>(f.data.size()),
                  Z_DEFAULT_COMPRESSION) != Z_OK)
      throw InputError(path + ": cannot compress the pixel data");
    body.resize(size);
  } else {
    body.assign(reinterpret_cast<const char*>(f.data.data()), f.data.size());
  }
  const bool detached = fs::path(path).extension() == ".mhd";
  const std::string data_name = fs::path(path).stem().string() + (f.compressed ? ".zraw" : ".raw");
  std::string h;
  h.reserve(256 + 160 * f.fields.size());
  h += "ObjectType = Image\nNDims = " + std::to_string(ndims) + "\n";
  if (!f.anatomical_orientation.empty()) h += "AnatomicalOrientation = " + f.anatomical_orientation + "\n";
  h += "BinaryData = True\nBinaryDataByteOrderMSB = False\n";
  h += "CenterOfRotation = " + list({}, ndims, 0) + "\n";
  h += std::string("CompressedData = ") + (f.compressed ? "True" : "False") + "\n";
  if (f.compressed) h += "CompressedDataSize = " + std::to_string(body.size()) + "\n";
  std::string dims;
  for (int d : f.dim_size) dims += (dims.empty() ? "" : " ") + std::to_string(d);
  h += "DimSize = " + dims + "\nElementNumberOfChannels = 1\n";
  h += "ElementSpacing = " + list(f.element_spacing, ndims, 1) + "\n";
  h += "Offset = " + list(f.offset, ndims, 0) + "\n";
  h += "TransformMatrix = " +
       list(f.transform_matrix.size() == identity.size() ? f.transform_matrix : identity, identity.size(), 0) + "\n";
  h += std::string("ElementType = ") + (f.element_type == ElementType::kUInt8 ? "MET_UCHAR" : "MET_USHORT") + "\n";
  for (const auto& [name, value] : f.fields) {
    BIFURC_CHECK_MSG(name.find_first_of("=\n") == std::string::npos && value.find('\n') == std::string::npos,
                     "field " << name);
    h += name + " = " + value + "\n";
  }
  h += "ElementDataFile = " + (detached ? data_name : std::string("LOCAL")) + "\n";
  if (detached) {
    WriteFileAtomic((fs::path(path).parent_path() / data_name).string(), body);
    WriteFileAtomic(path, h);
  } else {
    WriteFileAtomic(path, h + body);
  }
}

namespace {
// The detached data files a NRRD header names (its "data file" field: one name, or LIST and the
// names on the lines after the header), each checked to be a regular file before NrrdIO opens
// it: NrrdIO opens them even in its header pass, waits on a FIFO, and reads "-" from standard
// input. Numbered data files (a printf format with a range) are refused.
void CheckNrrdDataFiles(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line, value;
  bool list = false;
  for (size_t read = 0; std::getline(in, line) && read < (1u << 20); read += line.size() + 1) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) break;  // the end of the header
    for (const char* field : {"data file:", "datafile:"})
      if (line.rfind(field, 0) == 0) {
        value = line.substr(std::strlen(field));
        value.erase(0, value.find_first_not_of(" \t"));
      }
  }
  if (value.empty()) return;  // the data follow the header in this file
  std::vector<std::string> names;
  std::istringstream words(value);
  std::string first;
  words >> first;
  if (first == "LIST") {
    list = true;
    for (size_t n = 0; std::getline(in, line) && n < 100000; ++n) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) names.push_back(line);
    }
  } else if (value.find('%') != std::string::npos && std::distance(std::istream_iterator<std::string>(words),
                                                                   std::istream_iterator<std::string>()) >= 3) {
    throw InputError(path + ": data file: " + Printable(value) +
                     ": numbered data files are not read (one data file, a LIST of them, or the data in the header file)");
  } else {
    names.push_back(value);
  }
  for (const std::string& name : names) {
    const std::string shown = list ? "LIST: " + Printable(name) : Printable(name);
    if (name == "-") throw InputError(path + ": data file: - (standard input) is not read; name a file");
    const fs::path data = fs::path(name).is_absolute() ? fs::path(name) : fs::path(path).parent_path() / name;
    if (const FileProblem p = CheckRegularFile(data.string())) throw InputError(path + ": data file: " + shown + ": " + p.reason);
  }
}
}  // namespace

NrrdFile ReadNrrd(const std::string& path) {
  // The header file and each detached data file must be regular files: NrrdIO opens a FIFO
  // and waits, and reads a data file named "-" from standard input.
  if (const FileProblem p = CheckRegularFile(path))
    throw InputError(path + ": " + (p.missing     ? std::string("cannot open file")
                                    : p.directory ? std::string("is a directory, not a NRRD file")
                                                  : p.reason));
  CheckNrrdDataFiles(path);
  // The header alone first (the type and sizes, for the messages), then the data.
  std::string sizes_text;
  {
    std::unique_ptr<Nrrd, NrrdDeleter> header(nrrdNew());
    std::unique_ptr<NrrdIoState, IoStateDeleter> io(nrrdIoStateNew());
    io->skipData = AIR_TRUE;
    if (nrrdLoad(header.get(), path.c_str(), io.get()) != 0) throw InputError(path + ": header: " + BiffMessage());
    if (header->type != nrrdTypeUChar && header->type != nrrdTypeUShort)
      throw InputError(path + ": type: must be uint8 or uint16 (got " + airEnumStr(nrrdType, header->type) + ")");
    double expected = static_cast<double>(nrrdElementSize(header.get()));
    for (unsigned int a = 0; a < header->dim; ++a) {
      sizes_text += (a ? " " : "") + std::to_string(header->axis[a].size);
      expected *= static_cast<double>(header->axis[a].size);
    }
    // NrrdIO allocates what the header claims before it reads: bound it by what the file can
    // hold (gzip expands at most ~1032:1), unless the data is in other files.
    std::error_code ec;
    const double file_bytes = static_cast<double>(fs::file_size(path, ec));
    const bool detached = io->dataFNArr != nullptr && io->dataFNArr->len > 0;
    if (expected > double(1u << 30) * 4 || (!detached && expected > 1100.0 * file_bytes + 4096))
      throw InputError(path + ": sizes: " + sizes_text + " need " + ByteCountText(expected) +
                       " bytes, more than the file can hold");
  }
  std::unique_ptr<Nrrd, NrrdDeleter> nrrd(nrrdNew());
  std::unique_ptr<NrrdIoState, IoStateDeleter> io(nrrdIoStateNew());  // freed on failure too
  if (nrrdLoad(nrrd.get(), path.c_str(), io.get()) != 0)
    throw InputError(path + ": data: " + BiffMessage() + " (sizes " + sizes_text + ")");
  NrrdFile f;
  const Nrrd& n = *nrrd;
  f.type = n.type == nrrdTypeUChar ? ElementType::kUInt8 : ElementType::kUInt16;
  for (unsigned int a = 0; a < n.dim; ++a) {
    const NrrdAxisInfo& ax = n.axis[a];
    f.sizes.push_back(ax.size);
    f.kinds.push_back(ax.kind == nrrdKindUnknown ? std::string() : airEnumStr(nrrdKind, ax.kind));
    f.labels.push_back(ax.label ? ax.label : "");
    if (n.spaceDim == 3 && !std::isnan(ax.spaceDirection[0]))
      f.space_directions.push_back(Eigen::Vector3d(ax.spaceDirection[0], ax.spaceDirection[1], ax.spaceDirection[2]));
    else
      f.space_directions.push_back(std::nullopt);
  }
  if (n.space != nrrdSpaceUnknown) f.space = airEnumStr(nrrdSpace, n.space);
  if (n.spaceDim == 3 && !std::isnan(n.spaceOrigin[0]))
    f.space_origin = Eigen::Vector3d(n.spaceOrigin[0], n.spaceOrigin[1], n.spaceOrigin[2]);
  for (unsigned int i = 0; i < nrrdKeyValueSize(&n); ++i) {
    char* key = nullptr;
    char* value = nullptr;
    nrrdKeyValueIndex(&n, &key, &value, i);
    f.key_values.emplace_back(key ? key : "", value ? value : "");
    std::free(key);
    std::free(value);
  }
  const size_t bytes = nrrdElementNumber(&n) * nrrdElementSize(&n);
  const auto* p = static_cast<const uint8_t*>(n.data);
  if (p == nullptr || bytes == 0) throw InputError(path + ": data: no pixel data");
  f.data.assign(p, p + bytes);
  return f;
}

void WriteNrrd(const std::string& path, const NrrdFile& f) {
  const unsigned int dim = static_cast<unsigned int>(f.sizes.size());
  BIFURC_CHECK(dim >= 1 && dim <= NRRD_DIM_MAX);
  size_t expected = ElementBytes(f.type);
  for (size_t s : f.sizes) expected *= s;
  BIFURC_CHECK(f.data.size() == expected);
  std::unique_ptr<Nrrd, NrrdNixer> nrrd(nrrdNew());
  auto fail = [&](const std::string& what) { throw InputError(path + ": cannot write NRRD (" + what + ": " + BiffMessage() + ")"); };
  if (nrrdWrap_nva(nrrd.get(), const_cast<uint8_t*>(f.data.data()),
                   f.type == ElementType::kUInt8 ? nrrdTypeUChar : nrrdTypeUShort, dim, f.sizes.data()) != 0)
    fail("wrap");
  Nrrd& n = *nrrd;
  if (!f.space.empty()) {
    const int space = airEnumVal(nrrdSpace, f.space.c_str());
    BIFURC_CHECK_MSG(space != nrrdSpaceUnknown, "space " << f.space);
    if (nrrdSpaceSet(&n, space) != 0) fail("space");
    for (unsigned int a = 0; a < dim; ++a) {
      if (a < f.space_directions.size() && f.space_directions[a]) {
        for (int j = 0; j < 3; ++j) n.axis[a].spaceDirection[j] = (*f.space_directions[a])[j];
      } else {
        nrrdSpaceVecSetNaN(n.axis[a].spaceDirection);
      }
    }
    if (f.space_origin) {
      const double o[3] = {f.space_origin->x(), f.space_origin->y(), f.space_origin->z()};
      if (nrrdSpaceOriginSet(&n, o) != 0) fail("space origin");
    }
  }
  for (unsigned int a = 0; a < dim; ++a) {
    if (a < f.kinds.size() && !f.kinds[a].empty()) n.axis[a].kind = airEnumVal(nrrdKind, f.kinds[a].c_str());
    if (a < f.labels.size() && !f.labels[a].empty()) n.axis[a].label = airStrdup(f.labels[a].c_str());
  }
  for (const auto& [key, value] : f.key_values)
    if (nrrdKeyValueAdd(&n, key.c_str(), value.c_str()) != 0) fail("key " + key);
  std::unique_ptr<NrrdIoState, IoStateDeleter> io(nrrdIoStateNew());
  io->encoding = f.gzip && nrrdEncodingGzip->available() ? nrrdEncodingGzip : nrrdEncodingRaw;
  const std::string tmp = TempPath(path);  // ends in .nrrd: NrrdIO picks the format by extension
  const int status = nrrdSave(tmp.c_str(), &n, io.get());
  for (unsigned int a = 0; a < dim; ++a) {
    std::free(n.axis[a].label);
    n.axis[a].label = nullptr;
  }
  if (status != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    fail("save");
  }
  RenameInto(tmp, path);
}

}  // namespace bifurc::formats
