#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tp::bench {

// One worker process: a program and its arguments, run with a wall-clock limit; its stdout is
// discarded and its stderr goes to `stderr_file` (the last line explains a crash).
struct WorkerJob {
  std::vector<std::string> argv;  // argv[0]: the program's path
  double time_limit_s = 600;
  std::filesystem::path stderr_file;
};

// How a worker ended.
struct WorkerExit {
  enum class Kind { exited, signaled, timed_out, spawn_failed };
  Kind kind = Kind::exited;
  int code = 0;    // exit code (exited)
  int signal = 0;  // the signal that ended it (signaled)
  double wall_s = 0;
  std::string detail;  // "killed by signal 6 (Aborted)", "exceeded the 2 s limit", ...
};

// Runs the jobs in their own processes (posix_spawn, each in a process group of its own), at
// most `jobs` at a time, and reports each as it ends (completion order; the index says which).
// A job past its limit is killed with its whole process group (SIGKILL). If the parent is
// asked to stop (SIGINT, SIGTERM), every running worker is killed and InputError("interrupted")
// is thrown; the caller's output directory is then discarded.
using WorkerDone = std::function<void(std::size_t index, const WorkerExit& exit)>;
using WorkerStarted = std::function<void(std::size_t index)>;
void runWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerDone& done,
                const WorkerStarted& started = {});

// One job on its own, waited for (the isolation the pool gives each trial).
WorkerExit runIsolated(const WorkerJob& job);

// The last non-empty line of a file (a worker's stderr), at most `max_chars` long.
std::string lastLine(const std::filesystem::path& file, std::size_t max_chars = 300);

}  // namespace tp::bench
