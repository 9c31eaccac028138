# The installed CMake package: find_package(demir) gives demir::demir, demir::sdk,
# demir_add_plugin() and demir_warnings(), and the contract suites as imported executables
# (demir::task_type_contract, demir::cost_function_contract), so plugins build and are tested
# out of tree exactly as in-tree ones are. tests/sdk installs it and builds examples/ with it.
include(CMakePackageConfigHelpers)
install(TARGETS demir_sdk EXPORT demirTargets)
install(EXPORT demirTargets NAMESPACE demir:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demir)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/demirConfig.cmake.in
  ${CMAKE_BINARY_DIR}/demirConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demir
  PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/demirConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/demirConfig.cmake ${CMAKE_BINARY_DIR}/demirConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/DemirWarnings.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demir)

# Installed programs and plugins must find <prefix>/lib/libdemir.so wherever the prefix is
# (CMake strips the build tree's RPATH on install): relative RPATHs keep the install relocatable.
# Set here, after every folder has defined its targets, so no one else's CMakeLists must know.
function(demir_set_install_rpath dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    get_target_property(rpath ${t} INSTALL_RPATH)
    if(rpath)
      continue()  # the target chose its own
    endif()
    if(type STREQUAL "EXECUTABLE")
      set_target_properties(${t} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
    elseif(type STREQUAL "MODULE_LIBRARY")
      # <prefix>/lib/demir/plugins/libdemir_x.so -> <prefix>/lib
      set_target_properties(${t} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    demir_set_install_rpath(${sub})
  endforeach()
endfunction()
demir_set_install_rpath(${PROJECT_SOURCE_DIR})
