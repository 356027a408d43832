#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace tp::bench {

// Progress of a bench on stderr: on a terminal one bar that rewrites itself, with the elapsed
// time and an ETA from the mean time per finished trial; elsewhere (CI logs) one plain line per
// finished trial.
class ProgressReport {
 public:
  ProgressReport(std::size_t total, int jobs, bool quiet, std::FILE* out = stderr);
  void started();
  void finished(const std::string& trial, const std::string& outcome);
  void close();  // ends the bar's line

  // "1:02:03" / "2:03".
  static std::string clock(double seconds);

 private:
  void bar();

  std::size_t total_, done_ = 0, running_ = 0;
  std::string last_;  // the trial that finished last, and how
  int jobs_;
  bool quiet_, tty_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace tp::bench
