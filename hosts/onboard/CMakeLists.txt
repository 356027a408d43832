# The vehicle's side of a closed loop (SPEC §6), shared by the simulator and the RGator host:
# the mapping, the pending map changes and their delivery, the hybrid pipeline's ticks and the
# per-tick bookkeeping (timings, repairs, committed paths).
add_library(tp_onboard STATIC onboard_stack.cpp onboard_record.cpp)
target_include_directories(tp_onboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_onboard PUBLIC tp_core tp_perception)
