#pragma once

#include <filesystem>
#include <string_view>

namespace tp {

// A file that appears complete or not at all (SPEC §8: no partial output files). Writers put
// their bytes into tempPath(), a hidden file in the target's directory (so that the final
// rename stays on one file system and is atomic), then call commit(). Destroying an
// uncommitted AtomicOutput, e.g. while an exception unwinds, removes the temporary file.
class AtomicOutput {
 public:
  // Throws InputError when the target's directory does not exist.
  explicit AtomicOutput(std::filesystem::path target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& tempPath() const { return temp_; }
  // Renames the temporary onto the target (replacing an existing file). Throws InputError.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Writes `bytes` to `target` through an AtomicOutput. Throws InputError naming the file.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace tp
