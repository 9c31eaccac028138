# The loader against deliberately broken plugins, each its own library in its own folder.
set(broken_dir ${CMAKE_CURRENT_BINARY_DIR}/broken_plugins)
foreach(name wrong_abi wrong_size no_manifest throwing_factory bad_params duplicate_a duplicate_b task_kind)
  demir_add_plugin(test_${name} SOURCES broken/${name}.cpp OUTPUT_DIRECTORY ${broken_dir} NO_INSTALL)
  list(APPEND broken_targets test_${name})
endforeach()
# A file that ends in .so but is not a library at all.
file(WRITE ${broken_dir}/libdemir_not_a_library.so "this is text, not ELF\n")

add_executable(test_plugin_loader test_loader.cpp)
target_link_libraries(test_plugin_loader PRIVATE demir::sdk GTest::gmock GTest::gtest_main)
target_compile_definitions(test_plugin_loader PRIVATE
  BROKEN_PLUGIN_DIR="${broken_dir}" SHIPPED_PLUGIN_DIR="${DEMIR_PLUGIN_BUILD_DIR}")
add_dependencies(test_plugin_loader ${broken_targets} gpr)
demir_warnings(test_plugin_loader)
gtest_discover_tests(test_plugin_loader)

add_executable(test_plugin_boundary test_boundary_forwarding.cpp)
target_link_libraries(test_plugin_boundary PRIVATE GTest::gtest_main)
target_compile_definitions(test_plugin_boundary PRIVATE DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
demir_warnings(test_plugin_boundary)
gtest_discover_tests(test_plugin_boundary)
