#include "tp/params/param_values.hpp"

#include <stdexcept>

namespace tp {

ParamValues ParamValues::defaultsOf(const ParamSchema& schema) {
  ParamValues v;
  for (const auto& s : schema.specs())
    if (s.default_value) v.set(s.name, *s.default_value);
  return v;
}

void ParamValues::set(const std::string& name, ParamValue value, SourceMark where) {
  values_[name] = std::move(value);
  marks_[name] = std::move(where);
}

const ParamValue& ParamValues::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' was never declared");
  return it->second;
}

namespace {
template <class T>
const T& typed(const ParamValue& v, const std::string& name, const char* type) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("parameter '" + name + "' is not of type " + type);
}
}  // namespace

double ParamValues::number(const std::string& name) const {
  const ParamValue& v = get(name);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return double(*i);
  return typed<double>(v, name, "number");
}
std::int64_t ParamValues::integer(const std::string& name) const {
  return typed<std::int64_t>(get(name), name, "int");
}
bool ParamValues::boolean(const std::string& name) const {
  return typed<bool>(get(name), name, "bool");
}
const std::string& ParamValues::string(const std::string& name) const {
  return typed<std::string>(get(name), name, "string");
}
const std::vector<double>& ParamValues::numberList(const std::string& name) const {
  return typed<std::vector<double>>(get(name), name, "number_list");
}
const std::vector<std::string>& ParamValues::stringList(const std::string& name) const {
  return typed<std::vector<std::string>>(get(name), name, "string_list");
}
const StringMap& ParamValues::stringMap(const std::string& name) const {
  return typed<StringMap>(get(name), name, "string_map");
}

SourceMark ParamValues::where(const std::string& name) const {
  auto it = marks_.find(name);
  return it == marks_.end() ? SourceMark{} : it->second;
}

}  // namespace tp
