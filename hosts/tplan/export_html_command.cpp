#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "html_export.hpp"
#include "tp/diagnostics.hpp"
#include "viewer_page.hpp"

namespace tp::cli {

namespace fs = std::filesystem;

Action addExportHtmlCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export-html",
      "Write the web viewer of a run or benchmark directory as one offline HTML file");
  struct Options {
    std::string dir, out;
    viewer::ExportOptions exp;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("DIR", o->dir,
                  "A `tplan run --out` or `tplan bench --out` directory (docs/viewer.md)")
      ->required();
  cmd->add_option("--out", o->out, "The HTML file to write; default DIR/viewer.html");
  cmd->add_option("--trial-trajectory-hz", o->exp.trial_trajectory_hz,
                  "A benchmark's trials keep this many trajectory samples per second (0: all)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--trial-layers", o->exp.trial_layers,
                "Take the trials' view/ layers along too (tens of MB per trial)");
  return [o] {
    const fs::path out = o->out.empty() ? fs::path(o->dir) / "viewer.html" : fs::path(o->out);
    const std::string html = viewer::exportHtml(o->dir, viewer::viewerPage(), o->exp);
    // Written beside the target and renamed: a failed export leaves no partial file.
    const fs::path partial = out.string() + ".partial";
    {
      std::ofstream file(partial, std::ios::binary);
      file.write(html.data(), std::streamsize(html.size()));
      if (!file) {
        std::error_code ec;
        fs::remove(partial, ec);
        throw InputError(out.string() + ": cannot write");
      }
    }
    fs::rename(partial, out);
    std::cout << "tplan export-html: " << out.string() << " (" << html.size() / 1024 << " KiB)\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
