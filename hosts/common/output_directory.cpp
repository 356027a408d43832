#include "output_directory.hpp"

#include <unistd.h>

#include "tp/diagnostics.hpp"
#include "tp/io/atomic_file.hpp"

namespace tp::hosts {

namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(fs::path target)
    : target_(fs::absolute(target).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  const fs::path parent = target_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec)
    throw InputError(parent.string() +
                     ": cannot create the output's parent directory: " + ec.message());
  staging_ =
      parent / ("." + target_.filename().string() + ".staging-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec)
    throw InputError(staging_.string() + ": cannot create the staging directory: " + ec.message());
}

OutputDirectory::~OutputDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputDirectory::write(const std::string& name, std::string_view bytes) const {
  writeFileAtomically(staging_ / name, bytes);
}

void OutputDirectory::commit() {
  std::error_code ec;
  const fs::path old = target_.parent_path() /
                       ("." + target_.filename().string() + ".old-" + std::to_string(::getpid()));
  const bool had_previous = fs::exists(target_, ec);
  if (had_previous) {
    fs::rename(target_, old, ec);
    if (ec)
      throw InputError(target_.string() + ": cannot replace the previous output: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (had_previous) fs::rename(old, target_, ec);
    throw InputError(target_.string() + ": cannot move the output into place: " + ec.message());
  }
  committed_ = true;
  if (had_previous) fs::remove_all(old, ec);
}

}  // namespace tp::hosts
