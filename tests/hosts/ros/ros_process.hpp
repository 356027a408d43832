#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace tp::test {

// A child process with stdout and stderr in files, killed (SIGTERM, then SIGKILL) if it is
// still running when the object goes: the ROS tests' master, node and bag player.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& out,
               const std::filesystem::path& err);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The exit code once it ended within `timeout_s` (128 + signal when killed by one), or -1
  // when it is still running then.
  int wait(double timeout_s);
  void signal(int sig) const;
  bool running();

 private:
  pid_t pid_ = -1;
  int status_ = -1;
};

// A TCP port nothing listens on now (the kernel's pick), for a private ROS master.
int freeTcpPort();

// A ROS master (`rosmaster --core`) of its own on 127.0.0.1, with ROS_MASTER_URI, ROS_IP and
// ROS_HOME set in this process's environment for it (children inherit them), up when the
// constructor returns. Skips nothing: a master that does not come up fails the test.
class PrivateRosMaster {
 public:
  explicit PrivateRosMaster(const std::filesystem::path& dir);
  const std::string& uri() const { return uri_; }
  bool up() const { return up_; }

 private:
  std::string uri_;
  std::unique_ptr<ChildProcess> master_;
  bool up_ = false;
};

}  // namespace tp::test
