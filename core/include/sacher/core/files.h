#pragma once
// Files that must not be lost: written to a temporary file in the same folder, flushed to
// disk, then renamed over the target, so a reader sees the old or the new file, never half.
#include <string>

namespace sacher::core {

/// Writes `content` to `path` atomically (temp file + fsync + rename). Throws Error naming
/// the path when the folder is missing or unwritable.
void write_file_atomic(const std::string& path, const std::string& content);
/// Reads a whole file; throws Error naming the path when it cannot be read.
std::string read_file(const std::string& path);
/// Creates `dir` and its parents; throws Error naming it when that fails.
void make_dirs(const std::string& dir);
/// The temporary an atomic write of `path` goes through: <path>.tmp.<pid>, in the same folder.
std::string temporary_path(const std::string& path);
/// Removes the temporaries write_file_atomic left in `dir` (not its subfolders) when a process
/// was killed mid-write: files named <name>.tmp.<pid> whose process is gone. Returns how many.
int remove_stale_temporaries(const std::string& dir);
/// Whether `path` exists.
bool path_exists(const std::string& path);

}  // namespace sacher::core
