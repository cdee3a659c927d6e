#pragma once
/// @file
/// Output files that never look complete when a run failed: atomic writes (a temporary file
/// renamed into place), output folders cleared of a stale completion marker, and the check of a
/// file named inside an input file.

#include <string>

namespace bifurc {

/// Creates `dir` if needed and removes a stale `result.json` (the completion marker every
/// command writes last), so a failed run never leaves a folder that looks like a result.
/// Throws InputError naming the folder when it cannot be created or is a file.
void PrepareOutputDir(const std::string& dir);

/// The whole content of the file at `path`. A missing file, a folder, or a file that cannot be
/// read is an InputError naming the path ("PATH: cannot open file", "PATH: is a directory, not a
/// file", "PATH: cannot read file").
std::string ReadTextFile(const std::string& path);

/// What stands between `path` and reading it as a regular file, asked without throwing.
/// A path named inside an input file (a mask in frames.csv, a PLUS data file) is input too:
/// std::filesystem's throwing queries would let a name the system refuses escape as
/// std::filesystem_error, and opening a FIFO would wait for a writer for ever.
struct FileProblem {
  bool missing = false;    ///< nothing at the path (or a folder on the way is missing or a file)
  bool directory = false;  ///< a folder
  /// Empty when `path` is a regular file (or a link to one); else "file missing", "is a
  /// directory, not a file", "not a regular file (a FIFO, socket or device)", or the system's
  /// reason for a name it refuses ("File name too long", "Permission denied", ...).
  std::string reason;
  explicit operator bool() const { return !reason.empty(); }
};
FileProblem CheckRegularFile(const std::string& path);

/// Writes `text` to `path` through a temporary file and a rename: readers see the old file or
/// the whole new one, never a part. Throws InputError naming the path.
void WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace bifurc
