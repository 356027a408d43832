#pragma once

#include <string>
#include <vector>

#include "tp/params/param_spec.hpp"

namespace tp {

// The parameters a plugin or a config section declares, in declaration order.
class ParamSchema {
 public:
  ParamSchema() = default;
  ParamSchema(std::initializer_list<ParamSpec> specs);

  ParamSchema& add(ParamSpec spec);
  const ParamSpec* find(const std::string& name) const;
  const std::vector<ParamSpec>& specs() const { return specs_; }
  std::vector<std::string> names() const;

 private:
  std::vector<ParamSpec> specs_;
};

}  // namespace tp
