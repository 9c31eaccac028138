# Google Benchmark programs, one folder per part; each compares against a baseline in the same run.
file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT bench_dirs)
foreach(dir IN LISTS bench_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
