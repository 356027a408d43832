#pragma once

#include <cstring>
#include <filesystem>
#include <string>

namespace tp::test {

// A fresh directory under the system temp dir, removed when the object goes out of scope.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Writes `text` to a file in the directory and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// Bit-identical, the determinism tests' equality (NaN equals NaN, 0.0 differs from -0.0).
// memcmp, not std::bit_cast: the ROS tests are C++17.
inline bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The whole file as bytes; "" when it cannot be read.
std::string fileText(const std::filesystem::path& p);

// ../shared/data of the source tree (TP_SHARED_DATA overrides); empty if absent.
std::filesystem::path sharedDataDir();

std::string sourceDir();
std::string pluginDir();
std::string fixturePluginDir(const std::string& fixture);

// Runs a command through the shell; returns its exit code and captured stdout/stderr.
struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
CommandResult runCommand(const std::string& command);
// The command line that runs the tplan this build made with `args`.
std::string tplan(const std::string& args);

inline const std::string kAllLoam = "soil_labels: [loam], soil_fractions: [1]";

// The simulator's small scenario: a 30 m x 16 m synthetic world with Perlin relief of
// `amplitude_m` ("0.3"; "0.0" is flat) and no obstacles, all loam unless `soils` gives other
// synthetic-map keys (e.g. "soil_labels: [loam, grass], soil_fractions: [0.5, 0.5]"), the
// Jackal, the paper's three cost terms, Dubins on the 0.5 m x 16 lattice, VD-RRT* and VD-D*
// Lite on iteration budgets (so runs repeat bit for bit), from (3, 8) to (26, 8); `simulation`
// is the simulation: section.
std::string smallJackalScenario(const std::string& amplitude_m, const std::string& simulation,
                                const std::string& soils = kAllLoam);

// A vehicle file's text: a Jackal-sized differential-drive test car (R_min 0.5 m), for tests
// that write their own vehicle.yaml.
extern const char* const kVehicle;

}  // namespace tp::test
