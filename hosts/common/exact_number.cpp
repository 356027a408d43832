#include "exact_number.hpp"

#include <cstdio>

namespace tp::hosts {

std::string exactNumber(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  return buf;
}

std::string exactNumber(const std::optional<double>& d) { return d ? exactNumber(*d) : ""; }

}  // namespace tp::hosts
