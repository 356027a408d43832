#pragma once

#include <ompl/util/Console.h>

namespace tp::ompl_bridge {

// Raises OMPL's (process-wide) log threshold to at least `level` for its lifetime, for calls
// whose OMPL messages are known and already reported by us in a better form.
class ScopedOmplLogLevel {
 public:
  explicit ScopedOmplLogLevel(ompl::msg::LogLevel level) : saved_(ompl::msg::getLogLevel()) {
    if (level > saved_) ompl::msg::setLogLevel(level);
  }
  ~ScopedOmplLogLevel() { ompl::msg::setLogLevel(saved_); }
  ScopedOmplLogLevel(const ScopedOmplLogLevel&) = delete;
  ScopedOmplLogLevel& operator=(const ScopedOmplLogLevel&) = delete;

 private:
  ompl::msg::LogLevel saved_;
};

}  // namespace tp::ompl_bridge
