#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tp {

// Where in an input file something was found. Line and column are 1-based, 0 = unknown.
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;

  std::string str() const;  // "file:line:column", "file" or "" when unknown
};

struct Diagnostic {
  SourceMark where;
  std::string message;

  std::string str() const;  // "file:line:column: message"
};

// Collects every problem of an input so that a user sees all of them at once, not one per run.
class Diagnostics {
 public:
  void error(SourceMark where, std::string message);
  bool empty() const { return errors_.empty(); }
  std::size_t size() const { return errors_.size(); }
  const std::vector<Diagnostic>& errors() const { return errors_; }
  std::string str() const;  // one error per line
  // Throws InputError with every collected error when there is at least one.
  void throwIfAny() const;

 private:
  std::vector<Diagnostic> errors_;
};

// A number as an error message quotes it: 6 significant digits, as printf's %g.
std::string messageNumber(double v);

// "a, b, c", or "none" for no names: the list of known names an error message cites.
std::string joinedNames(const std::vector<std::string>& names);

// Bad input (exit code 2 in the CLI): a config, a file, a parameter out of range.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  ~InputError() override;  // out of line: one typeinfo, in tp_core, for every plugin
};

}  // namespace tp
