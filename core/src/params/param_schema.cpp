#include "tp/params/param_schema.hpp"

#include <stdexcept>

namespace tp {

ParamSchema::ParamSchema(std::initializer_list<ParamSpec> specs) {
  for (const auto& s : specs) add(s);
}

ParamSchema& ParamSchema::add(ParamSpec spec) {
  // A duplicate is a bug in the declaring code, not bad input.
  if (find(spec.name)) throw std::logic_error("parameter '" + spec.name + "' declared twice");
  specs_.push_back(std::move(spec));
  return *this;
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> ParamSchema::names() const {
  std::vector<std::string> n;
  for (const auto& s : specs_) n.push_back(s.name);
  return n;
}

}  // namespace tp
