#include "tp/config/vehicle_file.hpp"

#include "tp/config/schema_validation.hpp"

namespace tp {

Vehicle loadVehicleFile(const std::filesystem::path& file) {
  Diagnostics diags;
  const YamlNode root = loadYamlFile(file, diags);
  ParamValues values;
  if (root.node)
    values = validateSection(mappingEntries(root, "vehicle", diags), Vehicle::schema(), root.mark(),
                             "vehicle", diags);
  diags.throwIfAny();
  return Vehicle::fromParams(values);
}

}  // namespace tp
