#include "test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tp::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("tp-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& name, const std::string& text) const {
  const fs::path p = path_ / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

fs::path sharedDataDir() {
  if (const char* env = std::getenv("TP_SHARED_DATA")) return env;
  const fs::path p = fs::path(TP_SOURCE_DIR) / ".." / "shared" / "data";
  return fs::exists(p) ? p.lexically_normal() : fs::path{};
}

std::string sourceDir() { return TP_SOURCE_DIR; }

std::string smallJackalScenario(const std::string& amplitude_m, const std::string& simulation,
                                const std::string& soils) {
  const std::string src = sourceDir();
  return "seed: 3\nvehicle: {include: " + src + "/configs/vehicles/jackal.yaml}\n" +
         "map: {type: synthetic, cells_x: 300, cells_y: 160, resolution_m: 0.1, amplitude_m: " +
         amplitude_m + ", obstacle_density: 0.0, " + soils +
         "}\n"
         "cost_terms:\n"
         "  - {type: soil_bekker, table: " +
         src +
         "/configs/soils/paper.yaml}\n"
         "  - {type: slope}\n"
         "  - {type: attitude}\n"
         "primitives: {type: dubins, lattice_resolution_m: 0.5, heading_bins: 16}\n"
         "global_planner: {type: vd_rrt_star, max_iterations: 3000}\n"
         "local_repairer: {type: vd_dstar_lite, horizon_m: 15}\n"
         "hybrid: {repair_time_s: 30, reseed_time_s: 60, repair_slice_s: 30, "
         "repair_slice_iterations: 384}\n"
         "start: [3.0, 8.0, 0.0]\ngoal: [26.0, 8.0, 0.0]\n"
         "simulation: " +
         simulation + "\n";
}
std::string pluginDir() { return TP_PLUGIN_DIR; }
std::string fixturePluginDir(const std::string& fixture) {
  return std::string(TP_FIXTURE_PLUGIN_DIR) + "/" + fixture;
}

namespace {}  // namespace

CommandResult runCommand(const std::string& command) {
  TempDir tmp;
  const std::string full = command + " >" + (tmp / "out").string() + " 2>" + (tmp / "err").string();
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = fileText(tmp / "out");
  r.err = fileText(tmp / "err");
  return r;
}

const char* const kVehicle = R"(name: testcar
drive: differential
mass_kg: 17.0
wheels: 4
wheel_radius_m: 0.098
tyre_width_m: 0.04
wheelbase_m: 0.26
track_m: 0.38
footprint_length_m: 0.5
footprint_width_m: 0.43
min_turning_radius_m: 0.5
speed_mps: 1.0
pitch_limit_rad: 0.52
roll_limit_rad: 0.44
sinkage_limit: 0.8
)";

std::string tplan(const std::string& args) { return std::string(TP_TPLAN) + " " + args; }

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace tp::test
