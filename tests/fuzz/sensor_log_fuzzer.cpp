// A sensor log's manifest and CSV files through SensorLogReader (the public reader API; every
// scan is then loaded). The first byte picks the file the rest of the input replaces in a
// valid log written by SensorLogWriter.
#include <cstdint>
#include <string>

#include "sensor_log_template.hpp"

namespace {
namespace fs = std::filesystem;
const char* const kFiles[] = {"manifest.json", "scans.csv", "poses.csv", "soil.csv"};
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path log = tp::fuzz::writeTemplateLog();
  if (const char* out = tp::fuzz::seedOutDir()) {
    fs::create_directories(out);
    for (std::size_t i = 0; i < std::size(kFiles); ++i) {
      std::ifstream in(log / kFiles[i], std::ios::binary);
      const std::string bytes(std::istreambuf_iterator<char>(in), {});
      tp::fuzz::writeBytes(fs::path(out) / (std::string("written_") + kFiles[i]),
                           std::string(1, char(i)) + bytes);
    }
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const fs::path log = tp::fuzz::scratchDir() / "log";
  tp::fuzz::copyTemplateLog(tp::fuzz::scratchDir() / "template_log", log);
  tp::fuzz::writeBytes(log / kFiles[data[0] % std::size(kFiles)],
                       tp::fuzz::asText(data + 1, size - 1));
  tp::fuzz::expectOnlyInputError([&] {
    const tp::perception::SensorLogReader reader(log);
    for (std::size_t i = 0; i < reader.scanCount(); ++i) (void)reader.scan(i);
    (void)reader.meta();
  });
  return 0;
}
