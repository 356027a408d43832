#include "ros_process.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "test_support.hpp"

extern char** environ;

namespace tp::test {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& out,
                           const std::filesystem::path& err) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, args[0], &files, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0)
    throw std::runtime_error("cannot start " + argv[0] + " (output to " + out.string() + ")");
}

ChildProcess::~ChildProcess() {
  if (wait(0) >= 0) return;
  signal(SIGTERM);
  if (wait(5) >= 0) return;
  signal(SIGKILL);
  wait(5);
}

int ChildProcess::wait(double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (status_ < 0) {
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      break;
    }
    if (std::chrono::steady_clock::now() >= until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status_;
}

void ChildProcess::signal(int sig) const {
  if (status_ < 0) ::kill(pid_, sig);
}

bool ChildProcess::running() { return wait(0) < 0; }

int freeTcpPort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw std::runtime_error("no free TCP port");
  ::close(s);
  return ntohs(a.sin_port);
}

PrivateRosMaster::PrivateRosMaster(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const int port = freeTcpPort();
  uri_ = "http://127.0.0.1:" + std::to_string(port);
  ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
  ::setenv("ROS_IP", "127.0.0.1", 1);
  ::setenv("ROS_HOME", dir.c_str(), 1);
  ::setenv("ROS_LOG_DIR", (dir / "log").c_str(), 1);
  master_ = std::make_unique<ChildProcess>(
      std::vector<std::string>{"rosmaster", "--core", "-p", std::to_string(port)},
      dir / "master.out", dir / "master.err");
  // Up when it answers: rostopic asks the master for the topic list.
  for (int i = 0; i < 100 && master_->running(); ++i) {
    if (tp::test::runCommand("rostopic list").exit_code == 0) {
      up_ = true;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

}  // namespace tp::test
