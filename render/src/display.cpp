// DisplayGuard: a private Xvfb for headless runs, because Debian's VTK can only render via GLX.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "offscreen.h"
#include "oristudio/render/render.h"

namespace oristudio::render {
namespace {

bool exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

// True when an X server accepts a connection on display `n`. Xvfb listens on both the socket
// file and the Linux abstract socket; containers sometimes only share one of them.
bool x_socket_answers(int n) {
  const std::string path = "/tmp/.X11-unix/X" + std::to_string(n);
  for (int abstract = 0; abstract < 2; ++abstract) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return false;
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    // Abstract names start with a NUL byte and are not NUL-terminated.
    std::memcpy(addr.sun_path + abstract, path.c_str(), path.size());
    // Either the terminating NUL or the leading one: the length is the same.
    const socklen_t len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size() + 1);
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), len) == 0;
    ::close(fd);
    if (ok) return true;
  }
  return false;
}

// Display number of a local DISPLAY (":N", ":N.S", "unix:N"), or -1 for remote / other forms.
int local_display_number(const std::string& d) {
  std::string rest;
  if (d.rfind(':', 0) == 0)
    rest = d.substr(1);
  else if (d.rfind("unix:", 0) == 0)
    rest = d.substr(5);
  else
    return -1;
  if (rest.empty() || !std::isdigit(static_cast<unsigned char>(rest[0]))) return -1;
  return std::atoi(rest.c_str());
}

std::string tail_of_file(const std::string& path, size_t max_chars) {
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (s.size() > max_chars) s = "..." + s.substr(s.size() - max_chars);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Reaps `pid` if it has exited; returns true (and the status) when it is gone.
bool reaped(pid_t pid, int* status) {
  const pid_t r = ::waitpid(pid, status, WNOHANG);
  if (r == pid) return true;
  // ECHILD: the host ignores SIGCHLD, so the kernel reaps for us and only kill(0) can tell.
  if (r < 0 && errno == ECHILD) {
    *status = 0;
    return ::kill(pid, 0) != 0;
  }
  return false;
}

// SIGTERM, then SIGKILL after 5 s; reaps the child either way (callers then remove a stale lock).
void stop(pid_t pid) {
  if (pid <= 0) return;
  ::kill(pid, SIGTERM);
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline) {
    if (reaped(pid, &status)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
}

// The pid written in display `n`'s lock file, -1 if none.
long lock_owner(int n) {
  std::ifstream in("/tmp/.X" + std::to_string(n) + "-lock");
  long owner = -1;
  if (!(in >> owner)) return -1;
  return owner;
}

// Once `pid` is reaped, removes the lock and socket of display `n` if they are still `pid`'s,
// so the number is reusable. Needed after a SIGKILL, and also after a SIGTERM: under heavy load
// an Xvfb that exited on SIGTERM was seen to leave its lock behind (the render test
// "DisplayGuard starts a private Xvfb and stops it again" caught it).
void remove_stale_lock(int n, pid_t pid) {
  const std::string lock = "/tmp/.X" + std::to_string(n) + "-lock";
  if (lock_owner(n) != pid) return;
  ::unlink(lock.c_str());
  ::unlink(("/tmp/.X11-unix/X" + std::to_string(n)).c_str());
}

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

}  // namespace

std::string find_on_path(const std::string& exe) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path && *path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string cand = dir + "/" + exe;
    if (::access(cand.c_str(), X_OK) == 0) return cand;
  }
  return "";
}

namespace detail {

std::string display_problem() {
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) return "DISPLAY is not set";
  const int n = local_display_number(d);
  if (n >= 0 && !x_socket_answers(n))
    return std::string("DISPLAY=") + d + " is set but no X server answers on /tmp/.X11-unix/X" + std::to_string(n);
  return "";
}

}  // namespace detail

DisplayGuard::DisplayGuard() {
  const char* d = std::getenv("DISPLAY");
  had_display_ = d != nullptr;
  old_display_ = d ? d : "";
  if (d && *d) {
    message_ = detail::display_problem();
    available_ = message_.empty();
    if (available_)
      message_ = std::string("using DISPLAY=") + d;
    else
      message_ += "; unset DISPLAY to let OriStudio start a private Xvfb";
    return;
  }

  const std::string xvfb = find_on_path("Xvfb");
  if (xvfb.empty()) {
    message_ =
        "DISPLAY is not set and Xvfb is not on PATH: install xvfb (scripts/setup-deps.sh) "
        "or set DISPLAY";
    return;
  }

  // Two processes can pick the same free number at once; the loser's Xvfb exits at once
  // ("server already active"), so a few retries on the next numbers resolve the race.
  int failures = 0;
  for (int n = 90; n < 190 && failures < 5; ++n) {
    const std::string lock = "/tmp/.X" + std::to_string(n) + "-lock";
    const std::string sock = "/tmp/.X11-unix/X" + std::to_string(n);
    if (exists(lock) || exists(sock)) continue;

    const std::string disp = ":" + std::to_string(n);
    const std::string log = "/tmp/oristudio-xvfb-" + std::to_string(::getpid()) + "-" + std::to_string(n) + ".log";
    // Everything the child needs is prepared before fork(): after it, only async-signal-safe
    // calls are allowed because other threads may hold malloc locks.
    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    // -noreset: VTK opens and closes a connection per image; without it the server would
    // reinitialise itself every time the last client leaves.
    const char* argv[] = {xvfb.c_str(), disp.c_str(), "-screen",  "0",    "1920x1080x24",
                          "-nolisten",  "tcp",        "-noreset", nullptr};
    const pid_t parent = ::getpid();

    const pid_t pid = ::fork();
    if (pid < 0) {
      message_ = std::string("cannot fork to start Xvfb: ") + std::strerror(errno);
      if (log_fd >= 0) ::close(log_fd), ::unlink(log.c_str());
      if (null_fd >= 0) ::close(null_fd);
      return;
    }
    if (pid == 0) {
      // If OriStudio crashes, the kernel stops Xvfb instead of leaving an orphan. (Linux ties
      // this to the forking thread, so a guard should live on a thread that outlives it.)
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(127);
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      ::signal(SIGTERM, SIG_DFL);
      ::signal(SIGINT, SIG_DFL);
      ::signal(SIGHUP, SIG_DFL);
      // A Ctrl-C in the terminal goes to the foreground process group; the parent decides.
      ::setpgid(0, 0);
      if (null_fd >= 0) ::dup2(null_fd, 0);
      if (log_fd >= 0) ::dup2(log_fd, 1), ::dup2(log_fd, 2);
      ::execv(argv[0], const_cast<char* const*>(argv));
      ::_exit(127);
    }
    if (log_fd >= 0) ::close(log_fd);
    if (null_fd >= 0) ::close(null_fd);

    bool up = false, died = false;
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
      if (reaped(pid, &status)) {
        died = true;
        break;
      }
      // The server answering must be ours: when another process won the race for this number,
      // its Xvfb answers while ours is about to exit ("server already active").
      if (exists(sock) && lock_owner(n) == pid && x_socket_answers(n)) {
        up = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }

    if (up) {
      ::unlink(log.c_str());  // Xvfb keeps writing to the unlinked file; nothing is left behind
      pid_ = pid;
      ::setenv("DISPLAY", disp.c_str(), 1);
      available_ = true;
      message_ = "started Xvfb on " + disp + " (pid " + std::to_string(pid) + ")";
      return;
    }
    const std::string out = tail_of_file(log, 400);
    ::unlink(log.c_str());
    if (!died) {
      stop(pid);
      remove_stale_lock(n, pid);
      message_ = "Xvfb on " + disp + " did not accept connections within 10 s" + (out.empty() ? "" : ": " + out);
      return;
    }
    ++failures;
    message_ = "Xvfb on " + disp + " " + describe_exit(status) + (out.empty() ? "" : ": " + out);
  }
  if (message_.empty()) message_ = "no free X display number in :90..:189";
}

DisplayGuard::~DisplayGuard() {
  if (pid_ > 0) {
    const char* d = std::getenv("DISPLAY");
    const int n = d ? local_display_number(d) : -1;
    stop(pid_);
    if (n >= 0) remove_stale_lock(n, pid_);
    pid_ = -1;
    if (had_display_)
      ::setenv("DISPLAY", old_display_.c_str(), 1);
    else
      ::unsetenv("DISPLAY");
  }
}

}  // namespace oristudio::render
