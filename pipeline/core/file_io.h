#pragma once
/// @file
/// Output files that never look complete when a run failed: atomic writes (a temporary file
/// renamed into place) and output folders cleared of a stale completion marker.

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

/// Writes `text` to `path` through a temporary file and a rename: readers see the old file or
/// the whole new one, never a part. Throws InputError naming the path.
void WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace bifurc
