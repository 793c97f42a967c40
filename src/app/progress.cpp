#include "app/progress.hpp"

#include <csignal>
#include <ostream>

#include <fmt/format.h>

namespace wearplace::app {

namespace {

std::atomic<bool> g_stop{false};
struct sigaction g_old_int, g_old_term;

extern "C" void on_interrupt(int) {
  g_stop.store(true);
  // the next Ctrl-C is the default one: a run that does not stop can still be killed
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

std::string format_duration(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  if (s < 60) return fmt::format("{:.0f} s", s);
  const long t = static_cast<long>(s + 0.5);
  if (t < 3600) return fmt::format("{}:{:02d}", t / 60, static_cast<int>(t % 60));
  return fmt::format("{}:{:02d}:{:02d}", t / 3600, static_cast<int>(t / 60 % 60), static_cast<int>(t % 60));
}

ProgressReporter::ProgressReporter(std::ostream& err, bool terminal, std::string what)
    : err_(err), terminal_(terminal), what_(std::move(what)), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressReporter::update(long done, long total) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double pct = total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  const std::string left = time_left(done, total, elapsed, rate);
  if (terminal_) {
    if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    const int width = 30, filled = static_cast<int>(width * pct / 100.0);
    err_ << fmt::format("\r{} [{}{}] {:3.0f} % {}/{}, {:.0f}/s{}  ", what_, std::string(static_cast<std::size_t>(filled), '#'),
                        std::string(static_cast<std::size_t>(width - filled), '.'), pct, done, total, rate, left)
         << std::flush;
    drawn_ = true;
    return;
  }
  if (done < next_line_ && done < total) return;
  next_line_ = done + std::max(1L, total / 10);
  err_ << fmt::format("{}: {} of {} ({:.0f} %), {:.0f}/s, {} elapsed{}\n", what_, done, total, pct, rate, format_duration(elapsed), left);
}

std::string ProgressReporter::time_left(long done, long total, double elapsed, double rate) {
  if (done >= total) return ", done";
  // no estimate from the first moments (the reach screen rejects the first candidates at a much higher rate)
  if (elapsed < 1.0 || done * 50 < total || !(rate > 0)) return "";
  return ", " + format_duration(static_cast<double>(total - done) / rate) + " left";
}

void ProgressReporter::finish() {
  if (terminal_ && drawn_) err_ << '\n';
  drawn_ = false;
}

InterruptGuard::InterruptGuard() {
  g_stop.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>& InterruptGuard::stop_flag() { return g_stop; }

}  // namespace wearplace::app
