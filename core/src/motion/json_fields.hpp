#pragma once

// Field access for the lattice file readers: every missing or mistyped field is one InputError
// that names the file and the JSON path of the field.

#include <nlohmann/json.hpp>
#include <string>

#include "tp/diagnostics.hpp"

namespace tp::motion_json {

using nlohmann::json;
using nlohmann::ordered_json;  // for writing: fields in a readable order

// A value as it appears in the file, cut short for a message.
inline std::string shown(const json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

// "FILE: primitives[3].dx: expected an integer, got "x"".
[[noreturn]] inline void fail(const std::string& source, const std::string& path,
                              const std::string& what) {
  throw InputError(source + ": " + path + ": " + what);
}

inline const json& member(const json& object, const char* key, const std::string& source,
                          const std::string& path) {
  if (!object.is_object()) fail(source, path, "expected an object");
  const auto it = object.find(key);
  if (it == object.end()) fail(source, path, std::string("missing field '") + key + "'");
  return *it;
}

inline std::string child(const std::string& path, const char* key) {
  return path.empty() ? key : path + "." + key;
}

inline double number(const json& object, const char* key, const std::string& source,
                     const std::string& path) {
  const json& v = member(object, key, source, path);
  if (!v.is_number()) fail(source, child(path, key), "expected a number, got " + shown(v));
  return v.get<double>();
}

inline long long integer(const json& object, const char* key, const std::string& source,
                         const std::string& path) {
  const json& v = member(object, key, source, path);
  if (!v.is_number_integer())
    fail(source, child(path, key), "expected an integer, got " + shown(v));
  return v.get<long long>();
}

inline bool boolean(const json& object, const char* key, const std::string& source,
                    const std::string& path) {
  const json& v = member(object, key, source, path);
  if (!v.is_boolean()) fail(source, child(path, key), "expected true or false, got " + shown(v));
  return v.get<bool>();
}

inline std::string string(const json& object, const char* key, const std::string& source,
                          const std::string& path) {
  const json& v = member(object, key, source, path);
  if (!v.is_string()) fail(source, child(path, key), "expected a string, got " + shown(v));
  return v.get<std::string>();
}

inline const json& array(const json& object, const char* key, const std::string& source,
                         const std::string& path) {
  const json& v = member(object, key, source, path);
  if (!v.is_array()) fail(source, child(path, key), "expected a list, got " + shown(v));
  return v;
}

}  // namespace tp::motion_json
