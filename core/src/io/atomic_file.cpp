#include "tp/io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "tp/diagnostics.hpp"

namespace tp {
namespace fs = std::filesystem;

namespace {

// Unique among concurrent writers: the process id separates processes, the counter threads.
fs::path temporaryNameFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string name(1, '.');
  name += target.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return target.parent_path() / name;
}

}  // namespace

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) throw InputError(target_.string() + ": not a file name");
  const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(target_.string() + ": cannot write, directory " + dir.string() +
                     " does not exist");
  temp_ = temporaryNameFor(target_);
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ec;  // never throw from a destructor; a leftover is better than abort()
  fs::remove(temp_, ec);
}

void AtomicOutput::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw InputError(target_.string() + ": cannot write: " + ec.message());
  committed_ = true;
}

void writeFileAtomically(const fs::path& target, std::string_view bytes) {
  AtomicOutput out(target);
  {
    std::ofstream f(out.tempPath(), std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(target.string() + ": cannot write: " + std::strerror(errno));
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();  // close before checking: a full disk often shows only when flushing
    if (!f) throw InputError(target.string() + ": write failed: " + std::strerror(errno));
  }
  out.commit();
}

}  // namespace tp
