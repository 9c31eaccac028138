# The SDK: what a plugin author needs — registration macros, the kernel's interface headers
# (through demir::demir), demir_add_plugin(), and the contract suites every plugin must pass.
add_library(demir_sdk INTERFACE)
add_library(demir::sdk ALIAS demir_sdk)
set_target_properties(demir_sdk PROPERTIES EXPORT_NAME sdk)  # demir::sdk in the installed package too
target_include_directories(demir_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(demir_sdk INTERFACE demir::demir Boost::headers)
target_compile_definitions(demir_sdk INTERFACE BOOST_DLL_USE_STD_FS)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES cmake/DemirPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/demir)

# Contract suites, one folder per plugin kind (added as they exist).
file(GLOB contract_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/contract/*)
foreach(dir IN LISTS contract_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
