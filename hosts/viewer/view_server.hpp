#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace tp::viewer {

// The HTTP server of `tplan view` (Boost.Beast, one thread): the routes of view_routes.hpp,
// bound to 127.0.0.1 only, so that nothing off this machine can read the results.
class ViewServer {
 public:
  // Binds 127.0.0.1:`port` (0: any free port). Throws InputError when the port is taken.
  ViewServer(std::filesystem::path root, std::string page, unsigned short port);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  unsigned short port() const;
  // Ends run() on SIGINT or SIGTERM (Ctrl-C in the terminal of `tplan view`).
  void stopOnSignals();
  // Serves until stop().
  void run();
  // From any thread.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tp::viewer
