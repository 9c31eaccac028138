# demir_add_plugin(<target> SOURCES src... [LIBRARIES lib...] [OUTPUT_DIRECTORY dir] [NO_INSTALL])
#
# Builds a demir plugin: a MODULE library with hidden visibility, linked to the demir kernel,
# placed where the loader looks (the build tree's plugin folder by default) and installed into
# <prefix>/lib/demir/plugins (unless NO_INSTALL: test plugins). Works in the demir tree and out of tree after find_package(demir).
function(demir_add_plugin target)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "demir_add_plugin(${target}): SOURCES is required")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET demir::sdk)
    target_link_libraries(${target} PRIVATE demir::sdk ${ARG_LIBRARIES})
  else()
    message(FATAL_ERROR "demir_add_plugin(${target}): demir::sdk not found; call find_package(demir) first")
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set(out ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED DEMIR_PLUGIN_BUILD_DIR)
    set(out ${DEMIR_PLUGIN_BUILD_DIR})
  else()
    set(out ${CMAKE_BINARY_DIR}/plugins)
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "demir_${target}"
    LIBRARY_OUTPUT_DIRECTORY ${out}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(COMMAND demir_warnings)
    demir_warnings(${target})
  endif()
  if(NOT DEFINED DEMIR_PLUGIN_INSTALL_DIR)
    include(GNUInstallDirs)
    set(DEMIR_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/demir/plugins)
  endif()
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${DEMIR_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
