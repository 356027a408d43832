# The ROS 1 node and rosbag reader (hosts/ros) on Debian 12's ROS packages
# (scripts/debian-packages.txt, "ROS 1"). TP_WITH_ROS: AUTO builds them when the packages are
# there, ON requires them, OFF leaves them out; the rest of the project never needs them.
set(TP_WITH_ROS AUTO CACHE STRING "Build the ROS 1 node and rosbag reader: AUTO, ON or OFF")
set_property(CACHE TP_WITH_ROS PROPERTY STRINGS AUTO ON OFF)
set(TP_ROS_FOUND OFF)
if(NOT TP_WITH_ROS STREQUAL "OFF")
  pkg_check_modules(ROSCPP IMPORTED_TARGET roscpp)
  # rosbag_storage.pc requires a pluginlib.pc that Debian's (ROS 2) pluginlib does not ship,
  # so the bag library is found by hand; its headers include pluginlib's, class_loader's,
  # rcpputils', rcutils' and ament_index_cpp's, which Debian installs one directory deeper.
  find_path(TP_ROSBAG_INCLUDE rosbag/bag.h)
  find_library(TP_ROSBAG_STORAGE rosbag_storage)
  find_library(TP_ROSLZ4 roslz4)
  find_library(TP_CONSOLE_BRIDGE console_bridge)
  find_path(TP_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
  find_path(TP_CLASS_LOADER_INCLUDE class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
  find_path(TP_RCPPUTILS_INCLUDE rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
  find_path(TP_RCUTILS_INCLUDE rcutils/allocator.h PATH_SUFFIXES rcutils)
  find_path(TP_AMENT_INDEX_INCLUDE ament_index_cpp/get_package_prefix.hpp
            PATH_SUFFIXES ament_index_cpp)
  find_path(TP_ROS_MSGS_INCLUDE nav_msgs/Odometry.h)
  find_path(TP_ROS_CLOUD_INCLUDE sensor_msgs/PointCloud2.h)
  set(TP_ROS_PARTS ROSCPP_FOUND TP_ROSBAG_INCLUDE TP_ROSBAG_STORAGE TP_ROSLZ4 TP_CONSOLE_BRIDGE
      TP_PLUGINLIB_INCLUDE TP_CLASS_LOADER_INCLUDE TP_RCPPUTILS_INCLUDE TP_RCUTILS_INCLUDE
      TP_AMENT_INDEX_INCLUDE TP_ROS_MSGS_INCLUDE TP_ROS_CLOUD_INCLUDE)
  set(TP_ROS_MISSING "")
  foreach(part IN LISTS TP_ROS_PARTS)
    if(NOT ${part})
      list(APPEND TP_ROS_MISSING ${part})
    endif()
  endforeach()
  if(TP_ROS_MISSING STREQUAL "")
    set(TP_ROS_FOUND ON)
    add_library(tp_ros1_deps INTERFACE)
    target_include_directories(tp_ros1_deps SYSTEM INTERFACE ${TP_ROSBAG_INCLUDE}
      ${TP_PLUGINLIB_INCLUDE} ${TP_CLASS_LOADER_INCLUDE} ${TP_RCPPUTILS_INCLUDE}
      ${TP_RCUTILS_INCLUDE} ${TP_AMENT_INDEX_INCLUDE})
    target_link_libraries(tp_ros1_deps INTERFACE PkgConfig::ROSCPP ${TP_ROSBAG_STORAGE}
      ${TP_ROSLZ4} ${TP_CONSOLE_BRIDGE})
    message(STATUS "ROS 1: found; building hosts/ros (tplan ros, rosbag replay)")
  elseif(TP_WITH_ROS STREQUAL "ON")
    message(FATAL_ERROR "TP_WITH_ROS=ON but ROS 1 parts are missing: ${TP_ROS_MISSING} "
                        "(install the ROS 1 packages of scripts/debian-packages.txt)")
  else()
    message(STATUS "ROS 1: not found (${TP_ROS_MISSING}); hosts/ros is left out")
  endif()
endif()
