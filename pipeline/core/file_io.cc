#include "pipeline/core/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/core/check.h"

namespace bifurc {

namespace fs = std::filesystem;

void PrepareOutputDir(const std::string& dir) {
  std::error_code ec;
  if (dir.empty()) throw InputError("--out: must name a folder (got '')");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out " + dir + ": exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out " + dir + ": cannot create directory: " + ec.message());
  fs::remove(fs::path(dir) / "result.json", ec);
  if (ec) throw InputError("--out " + dir + ": cannot remove the old result.json: " + ec.message());
  // A folder we cannot write into fails now, before the work, not at the first output.
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError("--out " + dir + ": cannot write into the folder: " + std::strerror(errno));
}

std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return ss.str();
}

FileProblem CheckRegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);  // follows links, as opening does
  FileProblem p;
  if (s.type() == fs::file_type::not_found) {
    p.missing = true;
    p.reason = "file missing";
  } else if (ec) {
    p.reason = ec.message();
  } else if (s.type() == fs::file_type::directory) {
    p.directory = true;
    p.reason = "is a directory, not a file";
  } else if (s.type() != fs::file_type::regular) {
    p.reason = "not a regular file (a FIFO, socket or device)";
  }
  return p;
}

namespace {
// ": No space left on device" etc. from errno, or nothing when the stream set none.
std::string Reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }
}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& text) {
  // A name of our own next to the target (same file system, so the rename is atomic), unique
  // per process and call: two writers of one path never share a temporary file.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write file" + Reason());
    out << text;
    out.flush();
    // A full disk shows at the write, the flush or the close; the partial file goes.
    if (out) out.close();
    if (!out) {
      const std::string reason = Reason();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path + ": write failed" + reason);
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(path + ": cannot rename into place: " + ec.message());
  }
}

}  // namespace bifurc
