# demir_psplib: PSPLIB .sm instances and their optima, converted to demir missions
# (docs/psplib.md). Used by `demir import psplib`, `demir bench psplib` and their tests; the
# kernel knows nothing of it.
add_library(demir_psplib STATIC src/conversion.cpp src/instance.cpp src/optimum.cpp)
set_target_properties(demir_psplib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(demir_psplib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(demir_psplib PUBLIC demir::demir)
demir_warnings(demir_psplib)
# The fuzz build (tests/fuzz) compiles these itself, with its sanitizers.
set_property(GLOBAL PROPERTY DEMIR_PSPLIB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/conversion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/instance.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/optimum.cpp)
set_property(GLOBAL PROPERTY DEMIR_PSPLIB_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)
