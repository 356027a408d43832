#include <iostream>

#include "commands.hpp"
#include "view_directory.hpp"
#include "view_server.hpp"
#include "viewer_page.hpp"

namespace tp::cli {

Action addViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "Serve the web replay viewer of a run or benchmark directory on 127.0.0.1");
  struct Options {
    std::string dir;
    unsigned short port = 8765;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("DIR", o->dir,
                  "A `tplan run --out` or `tplan bench --out` directory (docs/viewer.md)")
      ->required();
  cmd->add_option("--port", o->port, "TCP port on 127.0.0.1 (0: any free port)")
      ->capture_default_str();
  return [o] {
    const viewer::ViewListing listing = viewer::listViewDirectory(o->dir);
    viewer::ViewServer server(o->dir, std::string(viewer::viewerPage()), o->port);
    server.stopOnSignals();
    // The URL line is what scripts wait for: flushed before serving.
    std::cout << "tplan view: " << viewer::toString(listing.kind) << " " << o->dir
              << " at http://127.0.0.1:" << server.port() << "/ (Ctrl-C stops)" << std::endl;
    server.run();
    return int(kOk);
  };
}

}  // namespace tp::cli
