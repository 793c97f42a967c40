#pragma once
// Progress of a long search on stderr: on a terminal a bar redrawn in place with rate and time left;
// otherwise (a nightly log) a plain line at every tenth, with the same figures. SIGINT (Ctrl-C) sets a
// stop flag that the search polls, so that it ends cleanly with exit code 130.

#include <atomic>
#include <chrono>
#include <iosfwd>
#include <string>

namespace wearplace::app {

class ProgressReporter {
 public:
  // `terminal`: redraw a bar in place (stderr is a terminal)
  ProgressReporter(std::ostream& err, bool terminal, std::string what);
  void update(long done, long total);  // serialised by the caller
  void finish();                        // ends the bar's line

 private:
  // ", 12 s left", ", done" at the end, or "" while no estimate can be made
  static std::string time_left(long done, long total, double elapsed, double rate);
  std::ostream& err_;
  bool terminal_;
  std::string what_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  long next_line_ = 0;
  bool drawn_ = false;
};

// "1:05" or "12 s"
std::string format_duration(double seconds);

// While alive, SIGINT and SIGTERM set stop_flag() instead of killing the process; the previous handlers
// come back on destruction. A second Ctrl-C kills at once (the default handler is back by then).
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static const std::atomic<bool>& stop_flag();
};

}  // namespace wearplace::app
