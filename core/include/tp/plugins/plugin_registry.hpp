#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tp/diagnostics.hpp"
#include "tp/plugins/plugin_descriptor.hpp"

namespace tp {

// A plugin that could not be made: bad library, failing factory, unknown type. Bad input for
// the CLI (exit code 2); the host survives it.
class PluginError : public InputError {
 public:
  explicit PluginError(const std::string& what) : InputError(what) {}
  ~PluginError() override;
};

struct PluginLoadProblem {
  std::filesystem::path file;  // a library or a directory
  std::string reason;
  std::string str() const { return file.string() + ": " + reason; }
};

// Finds and loads plugin libraries (Boost.DLL) from plugin directories only. Every `*.so` in a
// directory is tried; one that is not a TerrainPlanner plugin, was built against another
// interface version, or throws while describing itself is recorded as a problem, and the rest
// load. A world-writable directory or library is refused (anyone could plant code in it).
// Objects made by create() hold their library, so none outlives the code it runs.
class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // The plugin directory next to the running program (../lib/terrainplanner/plugins, in the
  // build tree and in an install), then each entry of TP_PLUGIN_PATH (colon-separated).
  static std::vector<std::filesystem::path> defaultDirectories();

  // Scans `dir` now. A type already loaded from an earlier directory wins; the later one is
  // recorded as a shadowing problem. Scanning the same directory twice is a no-op.
  void addDirectory(const std::filesystem::path& dir);
  void addDefaultDirectories();

  const std::vector<PluginLoadProblem>& problems() const;
  std::vector<std::filesystem::path> directories() const;
  // Sorted by kind, then type.
  std::vector<const PluginDescriptor*> plugins() const;
  const PluginDescriptor* find(PluginKind kind, const std::string& type) const;
  std::vector<std::string> typesOf(PluginKind kind) const;
  std::filesystem::path fileOf(const PluginDescriptor& d) const;

  // Makes an instance of `type`; throws PluginError naming the known types of that kind when
  // `type` is unknown, and the file and the reason when its factory throws.
  template <class T>
  std::shared_ptr<T> create(const std::string& type) const {
    return std::static_pointer_cast<T>(createErased(kindOf<T>(), type));
  }

 private:
  struct Impl;
  // Returns a shared_ptr<T> (as void) whose deleter keeps the library loaded until the object is
  // destroyed.
  std::shared_ptr<void> createErased(PluginKind kind, const std::string& type) const;

  std::unique_ptr<Impl> impl_;
};

// "unknown cost_term type 'slop' (known cost_term types: slope, soil_bekker); did you mean
// 'slope'?"
std::string unknownPluginMessage(const PluginRegistry& registry, PluginKind kind,
                                 const std::string& type);

}  // namespace tp
