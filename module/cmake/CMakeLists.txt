# The CMake package `Faithful`: find_package(Faithful) gives Faithful::Filters and Faithful::Core.
include(CMakePackageConfigHelpers)
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/FaithfulConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${FAITHFUL_CMAKE_DIR}/FaithfulConfig.cmake"
  INSTALL_DESTINATION "${FAITHFUL_CMAKE_DIR}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${FAITHFUL_CMAKE_DIR}/FaithfulConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${FAITHFUL_CMAKE_DIR}/FaithfulConfig.cmake"
  "${CMAKE_BINARY_DIR}/${FAITHFUL_CMAKE_DIR}/FaithfulConfigVersion.cmake"
  DESTINATION "${FAITHFUL_CMAKE_DIR}")
# The targets themselves (Faithful-targets.cmake, build and install trees) are exported
# by vtk_module_build(INSTALL_EXPORT FaithfulTargets).
