#include "tp/diagnostics.hpp"

#include <cstdio>
#include <sstream>

namespace tp {

InputError::~InputError() = default;

std::string SourceMark::str() const {
  if (file.empty()) return {};
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Diagnostic::str() const {
  const std::string w = where.str();
  return w.empty() ? message : w + ": " + message;
}

void Diagnostics::error(SourceMark where, std::string message) {
  errors_.push_back({std::move(where), std::move(message)});
}

std::string Diagnostics::str() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < errors_.size(); ++i) out << (i ? "\n" : "") << errors_[i].str();
  return out.str();
}

std::string messageNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string joinedNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

void Diagnostics::throwIfAny() const {
  if (!errors_.empty()) throw InputError(str());
}

}  // namespace tp
