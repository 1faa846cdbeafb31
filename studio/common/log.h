#pragma once
// What a run tells the person at the terminal: one updating progress line on a terminal, plain
// log lines otherwise (logs, CI). Everything goes to stderr.
#include <chrono>
#include <string>

#include "path/solver.h"

namespace oristudio::studio {

class Log {
 public:
  /// `quiet`: no info or progress lines; `silent`: no warnings either (an ensemble's cases: their
  /// warnings are in their summary.json).
  explicit Log(bool quiet, bool silent = false);
  void info(const std::string& m);
  void warn(const std::string& m);
  /// Replaces the progress line on a terminal; a log line otherwise.
  void progress(const std::string& m);
  /// Ends an open progress line (the next message starts on a fresh line).
  void end_progress();
  /// What the run is doing now ("stage 2/5  iteration 3"), shown before the increment ticker.
  void set_phase(const std::string& m) { phase_ = m; }
  /// The increment ticker of a path solve: on a terminal only, at most five updates a second.
  void increment(const PathProgress& p);
  bool tty() const { return tty_; }

 private:
  bool quiet_, silent_, tty_, open_ = false;
  std::string phase_;
  std::chrono::steady_clock::time_point last_tick_ = std::chrono::steady_clock::now();
};

}  // namespace oristudio::studio
