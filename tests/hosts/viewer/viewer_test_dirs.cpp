#include "viewer_test_dirs.hpp"

#include <fstream>
#include <sstream>

namespace tp::viewer::test_dirs {

namespace fs = std::filesystem;

namespace {
void put(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}
}  // namespace

void makeRun(const fs::path& dir, const std::string& outcome) {
  put(dir / "summary.json", "{\"outcome\": \"" + outcome + "\", \"path_length_m\": 3.5}\n");
  std::string csv = "t_s,x_m,y_m,yaw_rad,speed_mps\n";
  for (int i = 1; i <= 300; ++i)
    csv += std::to_string(i * 0.01) + "," + std::to_string(i * 0.01) + ",0,0,1\n";
  put(dir / "trajectory.csv", csv);
  put(dir / "plans.png", "\x89PNG not really");
  put(dir / "view/manifest.json",
      "{\"format\": \"terrainplanner-view\", \"format_version\": 1, \"note\": \"</script>\"}\n");
  put(dir / "view/layers/truth.elevation.u16", std::string("\x00\x01\x02\xff", 4));
  put(dir / ".staging-1/summary.json", "{}");
}

void makeBench(const fs::path& dir) {
  put(dir / "summary.json", "{\"planners\": [{\"name\": \"vd_rrt_star\", \"trials\": 1}]}\n");
  put(dir / "summary.md", "| planner |\n");
  put(dir / "trials.csv", "map,pair,planner,outcome\n0,0,vd_rrt_star,collision\n");
  makeRun(dir / "runs/0-0-vd_rrt_star");
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace tp::viewer::test_dirs
