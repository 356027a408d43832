#include "tp/config/yaml_source.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace tp {

namespace fs = std::filesystem;

namespace {

SourceMark markOf(const YAML::Mark& m, const std::shared_ptr<const fs::path>& file) {
  SourceMark s;
  s.file = file ? file->string() : std::string{};
  if (m.line >= 0) {  // yaml-cpp marks are 0-based; -1 means none
    s.line = m.line + 1;
    s.column = m.column + 1;
  }
  return s;
}

void collect(const YamlNode& mapping, const std::string& what, Diagnostics& diags,
             std::set<fs::path>& chain, std::vector<YamlEntry>& out);

void spliceInclude(const YamlNode& value, const std::string& what, Diagnostics& diags,
                   std::set<fs::path>& chain, std::vector<YamlEntry>& out) {
  if (!value.node.IsScalar()) {
    diags.error(value.mark(), "'include' of " + what + " must be a file name");
    return;
  }
  fs::path target = value.node.as<std::string>();
  if (target.is_relative()) target = value.dir() / target;
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(target, ec);
  if (chain.count(canonical)) {
    diags.error(value.mark(), "include cycle: '" + target.string() + "' includes itself");
    return;
  }
  // A device or a FIFO (/dev/zero, /dev/stdin) would be read forever.
  if (fs::exists(target, ec) && !fs::is_regular_file(target, ec)) {
    diags.error(value.mark(),
                "'include' of " + what + ": '" + target.string() + "' is not a regular file");
    return;
  }
  YamlNode included = loadYamlFile(target, diags);
  if (!included.node) return;
  if (!included.node.IsMap()) {
    diags.error(included.mark(), "included file for " + what + " must hold a mapping");
    return;
  }
  chain.insert(canonical);
  collect(included, what, diags, chain, out);
  chain.erase(canonical);
}

void collect(const YamlNode& mapping, const std::string& what, Diagnostics& diags,
             std::set<fs::path>& chain, std::vector<YamlEntry>& out) {
  std::vector<YamlEntry> local;
  for (auto it = mapping.node.begin(); it != mapping.node.end(); ++it) {
    const YamlNode key{it->first, mapping.file};
    const YamlNode value{it->second, mapping.file};
    if (!it->first.IsScalar()) {
      diags.error(key.mark(), "keys of " + what + " must be plain names");
      continue;
    }
    const std::string name = it->first.as<std::string>();
    auto same = [&](const YamlEntry& o) { return o.key == name; };
    if (name == "include") {
      spliceInclude(value, what, diags, chain, out);
    } else if (auto dup = std::find_if(local.begin(), local.end(), same); dup != local.end()) {
      diags.error(key.mark(), "duplicate key '" + name + "' in " + what + " (first at " +
                                  dup->key_mark.str() + ")");
    } else {
      local.push_back({name, key.mark(), value});
    }
  }
  // Keys written beside the include override the included ones.
  for (auto& e : local) {
    auto same = [&](const YamlEntry& o) { return o.key == e.key; };
    out.erase(std::remove_if(out.begin(), out.end(), same), out.end());
    out.push_back(std::move(e));
  }
}

}  // namespace

SourceMark YamlNode::mark() const { return markOf(node.Mark(), file); }

YamlNode loadYamlFile(const fs::path& file, Diagnostics& diags) {
  auto shared = std::make_shared<const fs::path>(file);
  std::ifstream in(file);
  if (!in) {
    diags.error({file.string(), 0, 0}, "cannot open the file");
    return {YAML::Node(), shared};
  }
  try {
    return {YAML::Load(in), shared};
  } catch (const YAML::Exception& e) {
    diags.error(markOf(e.mark, shared), "YAML syntax error: " + e.msg);
    return {YAML::Node(), shared};
  }
}

std::vector<YamlEntry> mappingEntries(const YamlNode& mapping, const std::string& what,
                                      Diagnostics& diags) {
  std::vector<YamlEntry> out;
  if (!mapping.node || mapping.node.IsNull()) return out;
  if (!mapping.node.IsMap()) {
    diags.error(mapping.mark(), what + " must be a mapping of key: value");
    return out;
  }
  std::set<fs::path> chain;
  if (mapping.file) {
    std::error_code ec;
    chain.insert(fs::weakly_canonical(*mapping.file, ec));
  }
  collect(mapping, what, diags, chain, out);
  return out;
}

}  // namespace tp
