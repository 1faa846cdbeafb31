#include "common/log.h"

#include <unistd.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace oristudio::studio {

Log::Log(bool quiet, bool silent) : quiet_(quiet || silent), silent_(silent), tty_(isatty(2)) {}

void Log::info(const std::string& m) {
  if (quiet_) return;
  end_progress();
  std::cerr << "oristudio: " << m << "\n";
}

void Log::warn(const std::string& m) {
  if (silent_) return;
  end_progress();
  std::cerr << "oristudio: warning: " << m << "\n";
}

void Log::progress(const std::string& m) {
  if (quiet_) return;
  if (tty_) {
    std::cerr << "\r\033[K" << m << std::flush;
    open_ = true;
  } else {
    std::cerr << "oristudio: " << m << "\n";
  }
}

void Log::end_progress() {
  if (open_) std::cerr << "\n";
  open_ = false;
}

void Log::increment(const PathProgress& p) {
  if (quiet_ || !tty_) return;
  const auto now = std::chrono::steady_clock::now();
  if (open_ && std::chrono::duration<double>(now - last_tick_).count() < 0.2) return;
  last_tick_ = now;
  std::ostringstream m;
  if (!phase_.empty()) m << phase_ << "  ";
  m << "increment " << p.step << " (" << static_cast<int>(100 * p.fraction) << " % of the path";
  const double left = p.seconds_left();
  if (std::isfinite(left) && p.seconds > 1) m << ", ~" << static_cast<int>(left + 0.5) << " s left";
  m << ")";
  progress(m.str());
}

}  // namespace oristudio::studio
