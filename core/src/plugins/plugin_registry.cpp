#include "tp/plugins/plugin_registry.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <sstream>

#include "tp/config/schema_validation.hpp"
#include "tp/diagnostics.hpp"
#include "tp/interface_version.hpp"
#include "tp/plugins/plugin_export.hpp"

static_assert(TP_PLUGIN_INTERFACE_VERSION == tp::kInterfaceVersion,
              "tp_core must be built with the interface version it declares");

namespace tp {

namespace fs = std::filesystem;
using Library = boost::dll::shared_library;

PluginError::~PluginError() = default;

struct PluginRegistry::Impl {
  struct Entry {
    fs::path file;
    std::shared_ptr<Library> library;
    const PluginDescriptor* descriptor;
  };
  std::vector<fs::path> dirs;
  std::vector<Entry> entries;
  std::vector<PluginLoadProblem> problems;

  void scan(const fs::path& dir);
  void load(const fs::path& file);
  void admit(const fs::path& file, std::shared_ptr<Library> lib, const PluginDescriptor& d);
  const Entry* find(PluginKind kind, const std::string& type) const;
};

namespace {

bool worldWritable(const fs::path& p) {
  std::error_code ec;
  const auto perms = fs::status(p, ec).permissions();
  return !ec && (perms & fs::perms::others_write) != fs::perms::none;
}

// The descriptor of a loaded library, after checking that it is a plugin of this interface.
const PluginDescriptor& descriptorOf(const Library& lib) {
  using namespace plugin_abi;
  if (!lib.has(kInterfaceVersionSymbol) || !lib.has(kDescriptorSymbol))
    throw PluginError(std::string("not a TerrainPlanner plugin: it exports no '") +
                      kDescriptorSymbol + "' (a plugin defines it with TP_PLUGIN(...))");
  const int version = lib.get_alias<InterfaceVersionFn>(kInterfaceVersionSymbol)();
  if (version != kInterfaceVersion)
    throw PluginError("built against plugin interface version " + std::to_string(version) +
                      ", this host speaks version " + std::to_string(kInterfaceVersion) +
                      "; rebuild the plugin against this TerrainPlanner");
  return lib.get_alias<DescriptorFn>(kDescriptorSymbol)();
}

}  // namespace

void PluginRegistry::Impl::scan(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    problems.push_back({dir, "plugin directory does not exist or is not a directory"});
    return;
  }
  if (worldWritable(dir)) {
    problems.push_back({dir, "plugin directory is world-writable; refusing to load code from it"});
    return;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
  std::sort(files.begin(), files.end());  // a deterministic load order decides shadowing
  for (const auto& f : files) load(f);
}

void PluginRegistry::Impl::load(const fs::path& file) {
  if (worldWritable(file)) {
    problems.push_back({file, "plugin library is world-writable; refusing to load it"});
    return;
  }
  try {
    auto lib = std::make_shared<Library>(
        boost::dll::fs::path(file.string()),
        boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    const PluginDescriptor& d = descriptorOf(*lib);
    admit(file, std::move(lib), d);
  } catch (const std::exception& e) {
    problems.push_back({file, e.what()});
  } catch (...) {
    problems.push_back({file, "threw a non-standard exception while loading"});
  }
}

void PluginRegistry::Impl::admit(const fs::path& file, std::shared_ptr<Library> lib,
                                 const PluginDescriptor& d) {
  if (d.type.empty()) throw PluginError("the plugin declares an empty type name");
  if (d.interface_version != kInterfaceVersion)
    throw PluginError("descriptor records interface version " +
                      std::to_string(d.interface_version) + ", expected " +
                      std::to_string(kInterfaceVersion));
  if (const Entry* first = find(d.kind(), d.type)) {
    problems.push_back({file, std::string(toString(d.kind())) + " '" + d.type +
                                  "' is already provided by " + first->file.string() +
                                  "; this one is ignored"});
    return;
  }
  entries.push_back({file, std::move(lib), &d});
}

const PluginRegistry::Impl::Entry* PluginRegistry::Impl::find(PluginKind kind,
                                                              const std::string& type) const {
  for (const auto& e : entries)
    if (e.descriptor->kind() == kind && e.descriptor->type == type) return &e;
  return nullptr;
}

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::defaultDirectories() {
  std::vector<fs::path> dirs;
  const fs::path exe = boost::dll::program_location().string();
  dirs.push_back(
      (exe.parent_path().parent_path() / "lib" / "terrainplanner" / "plugins").lexically_normal());
  if (const char* env = std::getenv("TP_PLUGIN_PATH")) {
    std::stringstream ss(env);
    for (std::string item; std::getline(ss, item, ':');)
      if (!item.empty()) dirs.push_back(item);
  }
  return dirs;
}

void PluginRegistry::addDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(dir, ec);
  if (ec) canonical = dir;
  if (std::find(impl_->dirs.begin(), impl_->dirs.end(), canonical) != impl_->dirs.end()) return;
  impl_->dirs.push_back(canonical);
  impl_->scan(canonical);
}

void PluginRegistry::addDefaultDirectories() {
  for (const auto& d : defaultDirectories()) addDirectory(d);
}

const std::vector<PluginLoadProblem>& PluginRegistry::problems() const { return impl_->problems; }

std::vector<fs::path> PluginRegistry::directories() const { return impl_->dirs; }

std::vector<const PluginDescriptor*> PluginRegistry::plugins() const {
  std::vector<const PluginDescriptor*> out;
  for (const auto& e : impl_->entries) out.push_back(e.descriptor);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) {
    return std::pair(int(a->kind()), a->type) < std::pair(int(b->kind()), b->type);
  });
  return out;
}

const PluginDescriptor* PluginRegistry::find(PluginKind kind, const std::string& type) const {
  const auto* e = impl_->find(kind, type);
  return e ? e->descriptor : nullptr;
}

std::vector<std::string> PluginRegistry::typesOf(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& e : impl_->entries)
    if (e.descriptor->kind() == kind) out.push_back(e.descriptor->type);
  std::sort(out.begin(), out.end());
  return out;
}

fs::path PluginRegistry::fileOf(const PluginDescriptor& d) const {
  for (const auto& e : impl_->entries)
    if (e.descriptor == &d) return e.file;
  return {};
}

std::string unknownPluginMessage(const PluginRegistry& r, PluginKind kind,
                                 const std::string& type) {
  const auto known = r.typesOf(kind);
  std::string msg = std::string("unknown ") + toString(kind) + " type '" + type + "' (known " +
                    toString(kind) + " types: " + joinedNames(known) + ")";
  const std::string near = closestMatch(type, known);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  return msg;
}

std::shared_ptr<void> PluginRegistry::createErased(PluginKind kind, const std::string& type) const {
  const Impl::Entry* e = impl_->find(kind, type);
  if (!e) throw PluginError(unknownPluginMessage(*this, kind, type));
  auto make = [&](const auto& factory) -> std::shared_ptr<void> {
    auto object = factory();
    if (!object) throw PluginError("factory returned no object");
    using T = typename std::decay_t<decltype(object)>::element_type;
    std::shared_ptr<Library> keep = e->library;
    return std::shared_ptr<T>(object.release(), [keep](T* p) { delete p; });
  };
  try {
    return std::visit(make, e->descriptor->factory);
  } catch (const std::exception& ex) {
    throw PluginError(e->file.string() + ": " + toString(kind) + " '" + type +
                      "' failed to construct: " + ex.what());
  } catch (...) {
    throw PluginError(e->file.string() + ": " + toString(kind) + " '" + type +
                      "' failed to construct: non-standard exception");
  }
}

}  // namespace tp
