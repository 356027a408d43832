#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tp/diagnostics.hpp"
#include "tp/params/param_schema.hpp"

namespace tp {

// Parameters after validation: every declared key has a value (given or default) of the
// declared type inside the declared range. Reading an undeclared key is a programming error and
// throws std::logic_error, so a typo in a plugin cannot silently read a default.
class ParamValues {
 public:
  ParamValues() = default;
  // Fills every default of the schema; used where no config section exists.
  static ParamValues defaultsOf(const ParamSchema& schema);

  void set(const std::string& name, ParamValue value, SourceMark where = {});

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  double number(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::vector<double>& numberList(const std::string& name) const;
  const std::vector<std::string>& stringList(const std::string& name) const;
  const StringMap& stringMap(const std::string& name) const;
  // Where the value was written (empty file for defaults), to point later errors at the YAML.
  SourceMark where(const std::string& name) const;

  const std::map<std::string, ParamValue>& all() const { return values_; }

 private:
  const ParamValue& get(const std::string& name) const;

  std::map<std::string, ParamValue> values_;
  std::map<std::string, SourceMark> marks_;
};

}  // namespace tp
