#include "worker_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <thread>

#include "tp/diagnostics.hpp"

extern char** environ;

namespace tp::bench {

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
void onStop(int) { g_stop = 1; }

// SIGINT/SIGTERM ask the pool to stop (killing its workers) for as long as it runs.
class StopHandlers {
 public:
  StopHandlers() {
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = onStop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &int_);
    sigaction(SIGTERM, &sa, &term_);
  }
  ~StopHandlers() {
    sigaction(SIGINT, &int_, nullptr);
    sigaction(SIGTERM, &term_, nullptr);
  }

 private:
  struct sigaction int_ {
  }, term_{};
};

struct Running {
  std::size_t index;
  pid_t pid;
  Clock::time_point start;
  double limit_s;
};

// Spawns the job in a new process group with default signal handling; -errno on failure.
pid_t spawn(const WorkerJob& job) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const std::string err = job.stderr_file.empty() ? "/dev/null" : job.stderr_file.string();
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t none, defaults;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc =
      job.argv.empty() ? EINVAL : posix_spawn(&pid, argv[0], &files, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&files);
  return rc == 0 ? pid : -rc;
}

WorkerExit classify(int status, double wall_s) {
  WorkerExit e;
  e.wall_s = wall_s;
  if (WIFEXITED(status)) {
    e.kind = WorkerExit::Kind::exited;
    e.code = WEXITSTATUS(status);
    e.detail = "exited with code " + std::to_string(e.code);
  } else if (WIFSIGNALED(status)) {
    e.kind = WorkerExit::Kind::signaled;
    e.signal = WTERMSIG(status);
    e.detail = "killed by signal " + std::to_string(e.signal) + " (" + strsignal(e.signal) + ")";
  }
  return e;
}

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Kills a worker with everything it started and reaps it.
void killGroup(pid_t pid) {
  kill(-pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

// Whatever still runs when the pool is left (a callback threw, the user interrupted) is killed.
class RunningSet {
 public:
  ~RunningSet() {
    for (const Running& r : list) killGroup(r.pid);
  }
  std::vector<Running> list;
};

}  // namespace

void runWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerDone& done,
                const WorkerStarted& started) {
  const StopHandlers handlers;
  RunningSet running;
  std::size_t next = 0;
  const std::size_t slots = std::size_t(std::max(1, parallel));
  while (next < jobs.size() || !running.list.empty()) {
    if (g_stop) throw InputError("interrupted: the running workers were stopped");
    while (running.list.size() < slots && next < jobs.size()) {
      const std::size_t i = next++;
      const auto t0 = Clock::now();
      const pid_t pid = spawn(jobs[i]);
      if (pid < 0) {
        WorkerExit e;
        e.kind = WorkerExit::Kind::spawn_failed;
        e.detail = "could not start " + (jobs[i].argv.empty() ? "" : jobs[i].argv[0]) + ": " +
                   std::strerror(-pid);
        done(i, e);
        continue;
      }
      running.list.push_back({i, pid, t0, jobs[i].time_limit_s});
      if (started) started(i);
    }
    bool ended = false;
    for (auto it = running.list.begin(); it != running.list.end();) {
      int status = 0;
      const pid_t w = waitpid(it->pid, &status, WNOHANG);
      const double wall = since(it->start);
      WorkerExit e;
      if (w == it->pid) {
        e = classify(status, wall);
      } else if (wall > it->limit_s) {
        killGroup(it->pid);
        e.kind = WorkerExit::Kind::timed_out;
        e.wall_s = wall;
        char buf[96];
        std::snprintf(buf, sizeof buf, "exceeded the %g s wall-clock limit and was killed",
                      it->limit_s);
        e.detail = buf;
      } else {
        ++it;
        continue;
      }
      const std::size_t index = it->index;
      it = running.list.erase(it);
      ended = true;
      done(index, e);
    }
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

WorkerExit runIsolated(const WorkerJob& job) {
  WorkerExit out;
  runWorkers({job}, 1, [&](std::size_t, const WorkerExit& e) { out = e; });
  return out;
}

std::string lastLine(const std::filesystem::path& file, std::size_t max_chars) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > max_chars) last = last.substr(0, max_chars) + "...";
  return last;
}

}  // namespace tp::bench
