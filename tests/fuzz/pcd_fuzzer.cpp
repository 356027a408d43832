// A PCD cloud through the project's PCD path: SensorLogReader::scan(), which vets the header
// and reads the cloud with pcl::PCDReader. The input replaces clouds/000000.pcd of a valid log.
#include <pcl/io/pcd_io.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "sensor_log_template.hpp"

namespace {
namespace fs = std::filesystem;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path log = tp::fuzz::writeTemplateLog();
  if (const char* out = tp::fuzz::seedOutDir()) {
    fs::create_directories(out);
    const fs::path cloud = log / "clouds" / "000000.pcd";
    fs::copy_file(cloud, fs::path(out) / "written_binary.pcd",
                  fs::copy_options::overwrite_existing);
    // The other two encodings PCL writes, so that the fuzzer starts inside their parsers.
    pcl::PCLPointCloud2 blob;
    if (pcl::io::loadPCDFile(cloud.string(), blob) != 0) std::abort();
    pcl::PCDWriter writer;
    if (writer.writeASCII((fs::path(out) / "written_ascii.pcd").string(), blob) != 0 ||
        writer.writeBinaryCompressed((fs::path(out) / "written_compressed.pcd").string(), blob) !=
            0)
      std::abort();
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
