// A PCD cloud through the project's PCD path: SensorLogReader::scan(), which vets the header
// and reads the cloud with pcl::PCDReader. The input replaces clouds/000000.pcd of a valid log.
#include <cstdint>
#include <string>

#include "sensor_log_template.hpp"

namespace {
namespace fs = std::filesystem;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path log = tp::fuzz::writeTemplateLog();
  if (const char* out = tp::fuzz::seedOutDir()) {
    fs::create_directories(out);
    fs::copy_file(log / "clouds" / "000000.pcd", fs::path(out) / "written_binary.pcd",
                  fs::copy_options::overwrite_existing);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path log = tp::fuzz::scratchDir() / "log";
  static const bool copied = [&] {
    tp::fuzz::copyTemplateLog(tp::fuzz::scratchDir() / "template_log", log);
    return true;
  }();
  (void)copied;
  tp::fuzz::writeBytes(log / "clouds" / "000000.pcd", tp::fuzz::asText(data, size));
  static const tp::perception::SensorLogReader reader(log);  // the CSVs stay valid
  tp::fuzz::expectOnlyInputError([&] { (void)reader.scan(0); });
  return 0;
}
