#pragma once

// Shared by the fuzzers: a scratch directory per process, writing an input to a file, and the
// one rule every fuzzer follows: a reader may refuse bad input only with tp::InputError.
// Anything else (another exception, a crash, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "tp/diagnostics.hpp"

namespace tp::fuzz {

// A directory of this process's own under the system's temp dir, removed at exit.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("tp-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return d;
  }();
  return dir;
}

inline void writeBytes(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `read`; an InputError is the reader's correct answer to bad input, everything else
// escapes to libFuzzer, which reports it as a crash.
template <class F>
void expectOnlyInputError(F&& read) {
  try {
    read();
  } catch (const tp::InputError&) {
  }
}

// Set TP_FUZZ_SEED_OUT=DIR to make a fuzzer write its generated seeds into DIR and exit,
// before libFuzzer starts (scripts/fuzz.sh does it to build the seed corpora).
inline const char* seedOutDir() { return std::getenv("TP_FUZZ_SEED_OUT"); }

}  // namespace tp::fuzz
