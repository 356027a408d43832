#include "ompl_oracle.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace tp::test {

namespace {

struct Record {
  std::uint64_t index;
  OracleAnswer answer;
};

void writeAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t w = ::write(fd, p, size);
    if (w <= 0) ::_exit(3);
    p += w;
    size -= std::size_t(w);
  }
}

// The child: answers [from, n), one write per answer below `careful_until`, then in batches.
[[noreturn]] void child(int fd, std::size_t from, std::size_t n, std::size_t careful_until,
                        std::size_t batch,
                        const std::function<OracleAnswer(std::size_t)>& compute) {
  // The reference's assertion messages would only clutter the test log, and its core dumps
  // cost far more than the answers.
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, STDERR_FILENO);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  std::vector<Record> buffer;
  for (std::size_t i = from; i < n; ++i) {
    buffer.push_back({i, compute(i)});
    if (i < careful_until || buffer.size() >= batch || i + 1 == n) {
      writeAll(fd, buffer.data(), buffer.size() * sizeof(Record));
      buffer.clear();
    }
  }
  ::close(fd);
  ::_exit(0);
}

}  // namespace

OracleAnswers askInChildren(std::size_t n, const std::function<OracleAnswer(std::size_t)>& compute,
                            std::size_t batch) {
  OracleAnswers out;
  out.values.assign(n, OracleAnswer{});
  out.answered.assign(n, false);
  std::size_t next = 0, careful_until = 0;
  while (next < n) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("askInChildren: pipe failed");
    std::fflush(nullptr);  // or the child would flush the parent's buffers a second time
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("askInChildren: fork failed");
    if (pid == 0) {
      ::close(fds[0]);
      child(fds[1], next, n, careful_until, batch, compute);
    }
    ::close(fds[1]);
    ++out.children;
    std::size_t resume = next;  // the first input without an answer
    Record r;
    std::size_t filled = 0;
    char* bytes = reinterpret_cast<char*>(&r);
    for (;;) {
      const ssize_t got = ::read(fds[0], bytes + filled, sizeof(Record) - filled);
      if (got <= 0) break;
      filled += std::size_t(got);
      if (filled < sizeof(Record)) continue;
      filled = 0;
      out.values[r.index] = r.answer;
      out.answered[r.index] = true;
      resume = r.index + 1;
    }
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;
    if (resume < careful_until) {  // it died on exactly this input
      out.aborted.push_back(resume);
      next = resume + 1;
      careful_until = 0;
    } else {  // somewhere in the unfinished batch: replay it one answer at a time
      next = resume;
      careful_until = resume + batch;
    }
  }
  return out;
}

}  // namespace tp::test
