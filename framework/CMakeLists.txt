# The kernel: mission model, config, plugin loading, selection, agents, simulation runner.
# It knows no engine: it never includes or links Box2D, ODE or ZeroMQ (tests/kernel checks).
configure_file(include/demir/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/demir/version.hpp @ONLY)

file(GLOB_RECURSE kernel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE kernel_protos CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/*.proto)
# tests/fuzz compiles some of these again with clang's instrumentation: it takes them from
# here, so that its list is always the kernel's own.
set_property(GLOBAL PROPERTY DEMIR_KERNEL_SOURCES ${kernel_sources})

add_library(demir SHARED ${kernel_sources})
add_library(demir::demir ALIAS demir)
set_target_properties(demir PROPERTIES OUTPUT_NAME demir VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME demir)
target_include_directories(demir PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(demir
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE Boost::headers PkgConfig::ISAL spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(demir PRIVATE BOOST_DLL_USE_STD_FS DEMIR_KERNEL_BUILDING)
# Only the loader needs the plugin folders: the build tree's path on every file's command line
# made each build folder recompile the whole kernel.
set_source_files_properties(src/plugin/loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "DEMIR_PLUGIN_BUILD_DIR=\"${DEMIR_PLUGIN_BUILD_DIR}\";DEMIR_PLUGIN_INSTALL_DIR=\"${CMAKE_INSTALL_PREFIX}/${DEMIR_PLUGIN_INSTALL_DIR}\"")
demir_warnings(demir)

if(kernel_protos)
  # The wire protocol (docs/protocol.md): generated into the build tree, compiled into the kernel.
  target_link_libraries(demir PUBLIC protobuf::libprotobuf)
  target_include_directories(demir PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/proto>)
  set(proto_out ${CMAKE_CURRENT_BINARY_DIR}/proto)
  file(MAKE_DIRECTORY ${proto_out})
  target_sources(demir PRIVATE ${kernel_protos})
  protobuf_generate(TARGET demir LANGUAGE cpp PROTOC_OUT_DIR ${proto_out}
    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/proto)
endif()

install(TARGETS demir EXPORT demirTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/demir/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/demir)
