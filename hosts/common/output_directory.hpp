#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace tp::hosts {

// An output directory that appears complete or not at all. Files are written into a staging
// directory beside the target; commit() swaps it in place of the target (replacing a previous
// run's output). If the host fails before commit(), the staging directory is removed and the
// previous output, if any, is untouched.
class OutputDirectory {
 public:
  explicit OutputDirectory(std::filesystem::path target);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  // Where to write now.
  const std::filesystem::path& staging() const { return staging_; }
  std::filesystem::path path(const std::string& name) const { return staging_ / name; }
  // Writes `bytes` as the staged file `name`, whole or not at all (temporary name + rename);
  // a failed write (a full disk) throws InputError, so that commit() is never reached with a
  // half-written file staged.
  void write(const std::string& name, std::string_view bytes) const;
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace tp::hosts
