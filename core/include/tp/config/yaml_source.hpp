#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tp/diagnostics.hpp"

namespace tp {

// A YAML node together with the file it was read from, so that every message can point at
// FILE:LINE:COLUMN even across `include:`.
struct YamlNode {
  YAML::Node node;
  std::shared_ptr<const std::filesystem::path> file;

  YamlNode() = default;
  YamlNode(YAML::Node n, std::shared_ptr<const std::filesystem::path> f)
      : node(std::move(n)), file(std::move(f)) {}
  YamlNode(const YamlNode&) = default;
  YamlNode(YamlNode&&) = default;
  // YAML::Node::operator= writes into the node it refers to (it would change the parsed
  // document); assigning a YamlNode must rebind instead, so containers can move entries.
  YamlNode& operator=(const YamlNode& o) {
    node.reset(o.node);
    file = o.file;
    return *this;
  }
  YamlNode& operator=(YamlNode&& o) { return *this = static_cast<const YamlNode&>(o); }

  SourceMark mark() const;
  std::filesystem::path dir() const { return file ? file->parent_path() : std::filesystem::path{}; }
};

// One key of a mapping after includes are merged: the key's own mark and its value.
struct YamlEntry {
  std::string key;
  SourceMark key_mark;
  YamlNode value;
};

// Parses a YAML file. A syntax error or an unreadable file becomes one diagnostic with the
// position yaml-cpp reports; the result is then a null node.
YamlNode loadYamlFile(const std::filesystem::path& file, Diagnostics& diags);

// The entries of a mapping in file order. `include: PATH` (relative to the including file)
// splices in the mapping of another file; keys written beside the include override it, so
// `vehicle: {include: vehicles/jackal.yaml, speed_mps: 0.5}` works. Include cycles, a missing
// file and a non-mapping are reported. `what` names the section in messages.
std::vector<YamlEntry> mappingEntries(const YamlNode& mapping, const std::string& what,
                                      Diagnostics& diags);

}  // namespace tp
