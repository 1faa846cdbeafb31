#pragma once
// SIGINT and SIGTERM during a run (docs/reliability.md). The handler only records the signal;
// the run notices it at the next boundary (a converged increment of a path solve, an optimizer
// iteration, a finished stage, a written output format), stops computing, writes what finished
// with a summary saying `interrupted`, and exits with 128 + the signal (130, 143). The handler is
// installed with SA_RESETHAND: a second signal ends the process at once (the output folder is
// then left as it was before the run; see output_folder.h).
#include <stdexcept>
#include <string>

namespace oristudio::studio {

/// Thrown at a boundary after a signal arrived.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT / SIGTERM handlers for its lifetime (and restores the previous ones).
class InterruptHandler {
 public:
  InterruptHandler();
  ~InterruptHandler();
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;
};

/// The signal received since the handler was installed, 0 if none.
int interrupt_signal();
/// Throws Interrupted if a signal was received.
void check_interrupt();
/// "SIGINT", "SIGTERM".
std::string signal_name(int signal);

/// Test hook (docs/reliability.md): with ORISTUDIO_TEST_SIGNAL="<point>=<n>:<SIGNAL>" in the
/// environment, e.g. "after-stage=4:SIGKILL", the run sends itself SIGNAL when it passes `point`
/// for the n-th time (stage n finished and written, optimizer iteration n recorded, an optimizer
/// iteration of stage n recorded), so that tests interrupt, kill or stop a run at a given moment
/// without timing. Points: "after-stage", "after-iteration", "in-stage". Signals: SIGINT,
/// SIGTERM, SIGKILL, SIGSTOP.
void test_signal_point(const std::string& point, int n);

}  // namespace oristudio::studio
