# The RGator host's ROS 1 side (issue 9, an optional component: cmake/Ros1.cmake): PointCloud2,
# Odometry and PoseStamped into a replay log, the rosbag reader and writer, and the live node.
add_library(tp_ros1 STATIC point_cloud2_scan.cpp point_cloud2_gate.cpp ros_messages.cpp ros_inputs.cpp
            rosbag_gate.cpp rosbag_log.cpp
            ros_node.cpp history_window.cpp
            ros_host.cpp)
target_include_directories(tp_ros1 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_ros1 PUBLIC tp_rgator tp_ros1_deps)
# ROS 1's generated message headers use std::allocator<void>::rebind, which C++20 removed, and
# tp_core's interface asks for C++20: these sources (the only ones that include a ROS header)
# are compiled as C++17, the flag a source's options append after the target's. The project's
# headers they include are C++17-clean; the public headers here include no ROS header.
get_target_property(TP_ROS1_SOURCES tp_ros1 SOURCES)
set_source_files_properties(${TP_ROS1_SOURCES} PROPERTIES COMPILE_OPTIONS -std=c++17)
