#include "progress_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace tp::bench {

ProgressReport::ProgressReport(std::size_t total, int jobs, bool quiet, std::FILE* out)
    : total_(total),
      jobs_(jobs),
      quiet_(quiet),
      tty_(isatty(fileno(out)) != 0),
      out_(out),
      t0_(std::chrono::steady_clock::now()) {}

std::string ProgressReport::clock(double s) {
  const long t = std::lround(std::max(0.0, s));
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

void ProgressReport::started() {
  ++running_;
  if (tty_ && !quiet_) bar();
}

void ProgressReport::finished(const std::string& trial, const std::string& outcome) {
  ++done_;
  running_ = running_ ? running_ - 1 : 0;
  if (quiet_) return;
  last_ = trial + " " + outcome;
  if (tty_) return bar();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  std::fprintf(out_, "[%zu/%zu] %s: %s (elapsed %s, ETA %s)\n", done_, total_, trial.c_str(),
               outcome.c_str(), clock(elapsed).c_str(),
               clock(elapsed / double(done_) * double(total_ - done_)).c_str());
  std::fflush(out_);
}

void ProgressReport::bar() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  constexpr int kWidth = 30;
  const double f = total_ ? double(done_) / double(total_) : 1.0;
  std::string b(std::size_t(std::lround(f * kWidth)), '#');
  b.resize(kWidth, '.');
  const std::string eta =
      done_ ? clock(elapsed / double(done_) * double(total_ - done_)) : std::string("?");
  std::fprintf(out_,
               "\r[%s] %zu/%zu %3.0f%%  %s elapsed, ETA %s, %zu running (--jobs %d)  %-30.30s",
               b.c_str(), done_, total_, 100.0 * f, clock(elapsed).c_str(), eta.c_str(), running_,
               jobs_, last_.c_str());
  std::fflush(out_);
}

void ProgressReport::close() {
  if (tty_ && !quiet_) std::fputc('\n', out_);
}

}  // namespace tp::bench
