// The headers most of a target's translation units parse, compiled once per target
// (cmake/PrecompiledHeaders.cmake). A library's headers join only where its include path is
// on the target's: Eigen, PCL and OMPL live outside /usr/include, so __has_include is true
// exactly for the targets that link them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#if __has_include(<Eigen/Geometry>)
#include <Eigen/Core>
#include <Eigen/Geometry>
#endif
#if __has_include(<pcl/point_types.h>)
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#endif
#if __has_include(<ompl/base/StateSpace.h>)
#include <ompl/base/StateSpace.h>
#endif
