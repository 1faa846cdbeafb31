#include "import_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace oristudio::patterns {

namespace {

std::string mib(std::uintmax_t bytes) {
  const double m = static_cast<double>(bytes) / (1 << 20);
  char buf[32];
  std::snprintf(buf, sizeof buf, m >= 10 ? "%.0f MiB" : "%.1f MiB", m);
  return buf;
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_import_file(const std::string& file, std::uintmax_t max_bytes) {
  auto fail = [&](const std::string& why) -> std::invalid_argument { return std::invalid_argument(file + ": " + why); };
  // O_NONBLOCK: opening a FIFO without a writer must not block; the type is checked on the
  // open descriptor (fstat), so the file checked is the file read.
  Fd f{::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw fail(std::string("cannot open (") + std::strerror(errno) + ")");
  struct stat st;
  if (::fstat(f.fd, &st) != 0) throw fail(std::string("cannot read (") + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode))
    throw fail(std::string("cannot import it: it is ") + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw fail("the file has " + mib(static_cast<std::uintmax_t>(st.st_size)) + ", more than the import limit of " +
               mib(max_bytes));
  // Back to blocking reads for a regular file; read at most max_bytes + 1 (the file may grow).
  ::fcntl(f.fd, F_SETFL, ::fcntl(f.fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  text.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  while (true) {
    if (got == text.size()) {
      if (text.size() > max_bytes)
        throw fail("the file grew to more than the import limit of " + mib(max_bytes) + " while being read");
      text.resize(std::min<std::uintmax_t>(max_bytes + 1, std::max<size_t>(4096, 2 * text.size())));
    }
    const ssize_t n = ::read(f.fd, &text[got], text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fail(std::string("cannot read (") + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  text.resize(got);
  return text;
}

std::pair<size_t, size_t> line_column(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  size_t line = 1, col = 1;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

std::string message_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace oristudio::patterns
