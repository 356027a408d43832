// tplan: the one command-line entry point of TerrainPlanner.
#include <iostream>
#include <map>

#include "commands.hpp"
#include "tp/diagnostics.hpp"

int main(int argc, char** argv) {
  using namespace tp::cli;
  CLI::App app{"TerrainPlanner: terrain-aware planning for off-road vehicles", "tplan"};
  app.set_version_flag("--version", "tplan 0.1.0");
  app.require_subcommand(1);
  std::map<std::string, Action> actions{
      {"plugins", addPluginsCommand(app)},
      {"validate", addValidateCommand(app)},
      {"run", addRunCommand(app)},
      {"replay", addReplayCommand(app)},
      {"steer", addSteerCommand(app)},
      {"primitives", addPrimitivesCommand(app)},
      {"costmap", addCostmapCommand(app)},
      {"plan", addPlanCommand(app)},
      {"bench-repair", addBenchRepairCommand(app)},
      {"view", addViewCommand(app)},
      {"export-html", addExportHtmlCommand(app)},
      {"bench", addBenchCommand(app)},
      {"bench-merge", addBenchMergeCommand(app)},
#ifdef TP_WITH_ROS
      {"ros", addRosCommand(app)},
      {"export-bag", addExportBagCommand(app)},
#endif
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    return actions.at(app.get_subcommands().front()->get_name())();
  } catch (const tp::InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kJobFailed;
  }
}
