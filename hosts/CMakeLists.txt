add_subdirectory(common)
add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(tplan)
