# Every plugin lives in plugins/<kind>/<name>/ with its own CMakeLists.txt calling demir_add_plugin().
include(DemirPlugin)
file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
list(SORT plugin_dirs)
foreach(dir IN LISTS plugin_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
