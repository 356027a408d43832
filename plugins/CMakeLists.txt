# One plugin per folder; each builds a MODULE library into the build's plugin directory.
add_subdirectory(slope)
