#include "plugin_listing.hpp"

namespace tp::hosts {

using nlohmann::json;

json paramValueToJson(const ParamValue& value) {
  return std::visit([](const auto& v) { return json(v); }, value);
}

json schemaToJson(const ParamSchema& schema) {
  json params = json::array();
  for (const auto& s : schema.specs()) {
    json p{{"name", s.name},
           {"type", toString(s.type)},
           {"default", s.default_value ? paramValueToJson(*s.default_value) : json(nullptr)},
           {"required", s.required()},
           {"unit", s.unit},
           {"min", s.min ? json(*s.min) : json(nullptr)},
           {"max", s.max ? json(*s.max) : json(nullptr)},
           {"doc", s.doc}};
    if (!s.choices.empty()) p["choices"] = s.choices;
    if (s.list_size) p["size"] = *s.list_size;
    params.push_back(std::move(p));
  }
  return params;
}

json pluginsToJson(const PluginRegistry& registry) {
  json out = json::array();
  for (const PluginDescriptor* d : registry.plugins())
    out.push_back({{"type", d->type},
                   {"kind", toString(d->kind())},
                   {"version", d->version},
                   {"interface_version", d->interface_version},
                   {"summary", d->summary},
                   {"file", registry.fileOf(*d).string()},
                   {"params", schemaToJson(d->params)}});
  return out;
}

}  // namespace tp::hosts
