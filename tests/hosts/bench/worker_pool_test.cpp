#include "worker_pool.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "bench_run.hpp"
#include "test_support.hpp"

namespace tp::bench {
namespace {

using ::testing::HasSubstr;

WorkerJob shell(const std::string& script, double limit_s = 60,
                const std::filesystem::path& err = {}) {
  return {{"/bin/sh", "-c", script}, limit_s, err};
}

// A process that calls abort(): the shell sends itself SIGABRT, as abort() does.
TEST(RunIsolated, AChildThatAbortsIsReportedAsSignalled) {
  test::TempDir dir;
  const WorkerExit e = runIsolated(
      shell("echo 'ompl/RRTXstatic.cpp:42: assertion failed' >&2; kill -ABRT $$", 60, dir / "err"));
  EXPECT_EQ(e.kind, WorkerExit::Kind::signaled);
  EXPECT_EQ(e.signal, SIGABRT);
  EXPECT_THAT(e.detail, HasSubstr("killed by signal 6"));
  EXPECT_EQ(lastLine(dir / "err"), "ompl/RRTXstatic.cpp:42: assertion failed");
}

bool gone(pid_t pid) {
  if (kill(pid, 0) != 0) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_s, comm, state;
  stat >> pid_s >> comm >> state;
  return state == "Z";  // killed, waiting for its reaper
}

// A hang past the limit is killed, and so is whatever the worker started.
TEST(RunIsolated, AHangPastTheLimitIsKilledWithItsChildren) {
  test::TempDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  const WorkerExit e =
      runIsolated(shell("sleep 30 & echo $! > " + (dir / "pid").string() + "; wait", 0.5));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(e.kind, WorkerExit::Kind::timed_out);
  EXPECT_THAT(e.detail, HasSubstr("0.5 s wall-clock limit"));
  EXPECT_GE(e.wall_s, 0.5);
  EXPECT_LT(wall, 20.0);  // not the 30 s the child would sleep
  pid_t child = 0;
  std::ifstream(dir / "pid") >> child;
  ASSERT_GT(child, 0);
  bool dead = false;
  for (int i = 0; i < 200 && !(dead = gone(child)); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(dead) << "the worker's child " << child << " survived";
}

TEST(RunIsolated, ExitCodesAndSpawnFailures) {
  const WorkerExit e = runIsolated(shell("exit 3"));
  EXPECT_EQ(e.kind, WorkerExit::Kind::exited);
  EXPECT_EQ(e.code, 3);
  const WorkerExit none = runIsolated({{"/nonexistent/tplan"}, 5, {}});
  EXPECT_EQ(none.kind, WorkerExit::Kind::spawn_failed);
  EXPECT_THAT(none.detail, HasSubstr("/nonexistent/tplan"));
}

TEST(RunWorkers, EveryJobIsReportedOnceWithItsIndexAtMostKAtATime) {
  test::TempDir dir;
  std::vector<WorkerJob> jobs;
  for (int i = 0; i < 7; ++i)
    jobs.push_back(shell("echo start >> " + (dir / "log").string() + "; sleep 0.0" +
                             std::to_string(7 - i) + "; echo end >> " + (dir / "log").string() +
                             "; exit " + std::to_string(i),
                         60));
  std::vector<int> codes(7, -1), seen(7, 0);
  runWorkers(jobs, 3, [&](std::size_t i, const WorkerExit& e) {
    ++seen[i];
    codes[i] = e.code;
  });
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(seen[i], 1);
    EXPECT_EQ(codes[i], i);
  }
  // At most 3 started before one ended.
  std::ifstream log(dir / "log");
  int running = 0, most = 0;
  for (std::string l; std::getline(log, l);)
    most = std::max(most, running += l == "start" ? 1 : -1);
  EXPECT_LE(most, 3);
  EXPECT_GE(most, 1);
}

// How the bench records a worker that left no row.
TEST(WorkerVerdict, SignalIsACrashAndTheLimitATimeout) {
  test::TempDir dir;
  TrialSpec t;
  t.index = 4;
  std::ofstream(dir / "worker.stderr") << "loading\nRRTXstatic: assertion `x' failed\n";
  WorkerExit e;
  e.kind = WorkerExit::Kind::signaled;
  e.signal = SIGABRT;
  e.detail = "killed by signal 6 (Aborted)";
  const TrialRow crash = workerRow("rrtx", t, e, dir.path());
  EXPECT_EQ(crash.outcome, "crash");
  EXPECT_EQ(crash.trial, 4u);
  EXPECT_EQ(crash.failure_reason,
            "worker killed by signal 6 (Aborted): RRTXstatic: assertion `x' failed");
  EXPECT_FALSE(crash.ran());
  e.kind = WorkerExit::Kind::timed_out;
  e.detail = "exceeded the 2 s wall-clock limit and was killed";
  EXPECT_EQ(workerRow("rrtx", t, e, dir.path()).outcome, "timeout");
  e.kind = WorkerExit::Kind::exited;
  e.code = 0;
  e.detail = "exited with code 0";
  EXPECT_THAT(workerRow("rrtx", t, e, dir.path()).failure_reason, HasSubstr("without a result"));
}

}  // namespace
}  // namespace tp::bench
