# The installed CMake package: find_package(demir) gives demir::demir and demir::sdk and
# demir_add_plugin(), so plugins build out of tree exactly as in-tree ones do.
include(CMakePackageConfigHelpers)
install(TARGETS demir_sdk EXPORT demirTargets)
install(EXPORT demirTargets NAMESPACE demir:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demir)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/demirConfig.cmake.in
  ${CMAKE_BINARY_DIR}/demirConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demir)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/demirConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/demirConfig.cmake ${CMAKE_BINARY_DIR}/demirConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demir)
