#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace oristudio {

std::string atomic_temp_path(const std::string& path) {
  return path + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
}

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& tmp, const char* what, int err) {
  if (!tmp.empty()) ::unlink(tmp.c_str());
  throw std::runtime_error("cannot write '" + path + "': " + what + ": " + std::strerror(err));
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& bytes) {
  const std::string tmp = atomic_temp_path(path);
  // O_EXCL is deliberately absent: a stale temp file from a crashed run with the same pid is
  // simply overwritten.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "", "cannot create temporary file", errno);

  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail(path, tmp, "write failed", err);
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  // Without fsync a crash after the rename can leave an empty file under the final name.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    fail(path, tmp, "fsync failed", err);
  }
  // close() is where NFS and full disks report deferred write errors.
  if (::close(fd) != 0) fail(path, tmp, "close failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path, tmp, "rename failed", errno);
}

void make_dirs(const std::string& dir) {
  if (dir.empty()) return;
  std::string cur = dir[0] == '/' ? "/" : "";
  size_t at = 0;
  while (at <= dir.size()) {
    size_t next = dir.find('/', at);
    if (next == std::string::npos) next = dir.size();
    const std::string part = dir.substr(at, next - at);
    at = next + 1;
    if (part.empty()) continue;
    cur += part + "/";
    if (::mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error("cannot create folder " + cur + ": " + std::strerror(errno));
  }
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::runtime_error("cannot create folder " + dir + ": a file of that name is in the way");
}

}  // namespace oristudio
