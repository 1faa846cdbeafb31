#include "atomic.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace oristudio::render::detail {

std::string temp_path(const std::string& path) {
  return path + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
}

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& tmp, const char* what, int err) {
  if (!tmp.empty()) ::unlink(tmp.c_str());
  throw std::runtime_error("cannot write '" + path + "': " + what + ": " + std::strerror(err));
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& bytes) {
  const std::string tmp = temp_path(path);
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
  // close() is where NFS and full disks report deferred write errors.
  if (::close(fd) != 0) fail(path, tmp, "close failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path, tmp, "rename failed", errno);
}

}  // namespace oristudio::render::detail
