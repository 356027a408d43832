// A disk that fills while results are written leaves no half-written file: each result is
// written to a temporary name and renamed, and a failed write throws before anything is
// committed. The full disk is a file-size limit (RLIMIT_FSIZE) in a child process, with
// SIGXFSZ ignored so that the write fails with EFBIG as on a full disk.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <functional>

#include "output_directory.hpp"
#include "results_io.hpp"
#include "run_summary.hpp"
#include "synthetic_rows.hpp"
#include "test_support.hpp"

namespace tp::fault {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr rlim_t kLimitBytes = 2048;

// Runs `write` in a child under the file-size limit; returns 0 when it threw InputError,
// 1 when it returned, 2 for any other exception.
int underFileSizeLimit(const std::function<void()>& write) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{kLimitBytes, kLimitBytes};
    setrlimit(RLIMIT_FSIZE, &limit);
    int code = 1;
    try {
      write();
    } catch (const InputError&) {
      code = 0;
    } catch (...) {
      code = 2;
    }
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

// Nothing but `allowed` is left in `dir` (no temporary, no partial file).
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

TEST(AtomicResults, ARunsOutputDirectoryIsNotCommittedWhenItsSummaryCannotBeWritten) {
  test::TempDir dir;
  const fs::path target = dir / "run";
  const std::string summary(4 * kLimitBytes, 'x');
  EXPECT_EQ(underFileSizeLimit([&] {
              hosts::OutputDirectory out(target);
              out.write("summary.json", summary);
              out.commit();
            }),
            0);
  EXPECT_FALSE(fs::exists(target / "summary.json"));
  EXPECT_THAT(leftovers(dir.path()), ::testing::IsEmpty());  // no staging dir, no temporary
  // Without the limit the same code commits the whole file.
  {
    hosts::OutputDirectory out(target);
    out.write("summary.json", summary);
    out.commit();
  }
  EXPECT_EQ(fs::file_size(target / "summary.json"), summary.size());
}

TEST(AtomicResults, ATrajectoryCsvThatDoesNotFitLeavesNoFile) {
  test::TempDir dir;
  sim::RunResult r;
  r.trajectory.resize(200);  // ~200 lines of 10 numbers: well over the limit
  EXPECT_EQ(underFileSizeLimit([&] { sim::writeTrajectoryCsv(r, dir / "trajectory.csv"); }), 0);
  EXPECT_THAT(leftovers(dir.path()), ::testing::IsEmpty());
}

TEST(AtomicResults, BenchResultsThatDoNotFitLeaveNoHalfWrittenSummaryOrTrials) {
  test::TempDir dir;
  const bench::BenchMeta meta = test::syntheticMeta();
  const auto rows = test::syntheticRows();
  EXPECT_EQ(underFileSizeLimit([&] { bench::writeResults(dir.path(), meta, {}, rows); }), 0);
  // Whatever was complete before the disk filled may stay; nothing is half-written.
  for (const std::string& name : leftovers(dir.path())) {
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
    EXPECT_NE(name, "summary.json");  // larger than the limit: it cannot be there whole
  }
  // The rows fit: trials.csv, if there, is the complete file that an unlimited write gives.
  test::TempDir whole;
  bench::writeResults(whole.path(), meta, {}, rows);
  ASSERT_GT(fs::file_size(whole / "summary.json"), kLimitBytes);
  if (fs::exists(dir / "trials.csv")) {
    EXPECT_EQ(fs::file_size(dir / "trials.csv"), fs::file_size(whole / "trials.csv"));
  }
}

}  // namespace
}  // namespace tp::fault
