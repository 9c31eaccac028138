# One folder per part of the system; each has its own CMakeLists.txt.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_dirs)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir MATCHES "/fuzz$")
    add_subdirectory(${dir})
  endif()
endforeach()
