#include "sacher/core/files.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sacher/core/check.h"

namespace sacher::core {

namespace {
constexpr char kTemporaryInfix[] = ".tmp.";
}  // namespace

std::string temporary_path(const std::string& path) {
  return path + kTemporaryInfix + std::to_string(::getpid());
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = temporary_path(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  SACHER_CHECK(fd >= 0, path << ": cannot write (" << std::strerror(errno) << ")");
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      SACHER_CHECK(false, path << ": write failed (" << std::strerror(err) << ")");
    }
    written += static_cast<size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    SACHER_CHECK(false, path << ": cannot replace the file (" << std::strerror(err) << ")");
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  SACHER_CHECK(in.good(), path << ": cannot read the file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void make_dirs(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  SACHER_CHECK(!ec, dir << ": cannot create the folder (" << ec.message() << ")");
  SACHER_CHECK(::access(dir.c_str(), W_OK) == 0, dir << ": the folder is not writable");
}

int remove_stale_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  int removed = 0;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const size_t at = name.rfind(kTemporaryInfix);
    if (at == std::string::npos || at == 0) continue;
    const std::string pid_text = name.substr(at + sizeof kTemporaryInfix - 1);
    // More than 18 digits is no pid (and would overflow stol).
    if (pid_text.empty() || pid_text.size() > 18 ||
        pid_text.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::stol(pid_text);
    // A live process (ours or another's) may still be writing it; ESRCH: no such process.
    if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    if (fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

bool path_exists(const std::string& path) { return std::filesystem::exists(path); }

}  // namespace sacher::core
