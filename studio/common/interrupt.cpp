#include "common/interrupt.h"

#include <signal.h>

#include <cstdlib>
#include <cstring>

namespace oristudio::studio {

namespace {

volatile sig_atomic_t g_signal = 0;

extern "C" void on_signal(int s) { g_signal = s; }

struct sigaction g_old_int, g_old_term;

}  // namespace

Interrupted::Interrupted(int signal) : std::runtime_error("interrupted by " + signal_name(signal)), signal_(signal) {}

InterruptHandler::InterruptHandler() {
  g_signal = 0;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof(sa));
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal takes the default action: the process ends
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptHandler::~InterruptHandler() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int interrupt_signal() { return g_signal; }

void check_interrupt() {
  if (const int s = g_signal) throw Interrupted(s);
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(signal);
  }
}

void test_signal_point(const std::string& point, int n) {
  static const std::string spec = [] {
    const char* e = std::getenv("ORISTUDIO_TEST_SIGNAL");
    return std::string(e ? e : "");
  }();
  if (spec.empty()) return;
  const auto eq = spec.find('='), colon = spec.find(':');
  if (eq == std::string::npos || colon == std::string::npos || spec.substr(0, eq) != point) return;
  if (std::atoi(spec.substr(eq + 1, colon - eq - 1).c_str()) != n) return;
  const std::string name = spec.substr(colon + 1);
  const int sig = name == "SIGINT"    ? SIGINT
                  : name == "SIGTERM" ? SIGTERM
                  : name == "SIGKILL" ? SIGKILL
                  : name == "SIGSTOP" ? SIGSTOP
                                      : 0;
  if (sig) ::raise(sig);
}

}  // namespace oristudio::studio
