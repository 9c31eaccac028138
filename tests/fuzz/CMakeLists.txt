# libFuzzer targets for every decoder of untrusted input (docs/fuzzing.md). Only added with
# -DDEMIR_BUILD_FUZZ=ON and clang; scripts/fuzz.sh builds and runs them.
#
# The decoders' sources are compiled here into a static library with coverage instrumentation
# and ASan/UBSan, instead of linking the shared kernel: libFuzzer is blind to code built without
# -fsanitize=fuzzer-no-link, and instrumenting only the kernel modules the targets need keeps
# the CI's clang build to about twenty files rather than the whole kernel.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DEMIR_BUILD_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

set(kernel ${PROJECT_SOURCE_DIR}/framework)

# Sanitizers are PUBLIC so every object and the final link agree; recover is off so UBSan
# findings abort like ASan ones and the fuzzer records them as crashes.
add_library(demir_fuzz_flags INTERFACE)
target_compile_options(demir_fuzz_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer -g)
target_link_options(demir_fuzz_flags INTERFACE -fsanitize=address,undefined)

# Every source of the kernel modules the decoders use, from the kernel's own list
# (framework/CMakeLists.txt): a file added, split or renamed there is compiled here too. A
# decoder that comes to need another module fails to link, naming the symbol; add the module.
# The linker takes from the static library only the objects the targets reach.
set(fuzz_modules core comms protocol config staffing mission)
get_property(kernel_sources GLOBAL PROPERTY DEMIR_KERNEL_SOURCES)
set(fuzz_sources)
set(modules_seen)
foreach(src ${kernel_sources})
  file(RELATIVE_PATH rel ${kernel}/src ${src})  # core/error.cpp
  string(REGEX MATCH "^[^/]+" module "${rel}")
  if(module IN_LIST fuzz_modules)
    list(APPEND fuzz_sources ${src})
    list(APPEND modules_seen ${module})
  endif()
endforeach()
foreach(module ${fuzz_modules})
  if(NOT module IN_LIST modules_seen)
    message(FATAL_ERROR "tests/fuzz: the kernel has no sources in src/${module}/ (renamed? update fuzz_modules)")
  endif()
endforeach()
# The PSPLIB reader (tools/psplib) is a decoder too.
get_property(psplib_sources GLOBAL PROPERTY DEMIR_PSPLIB_SOURCES)
get_property(psplib_include GLOBAL PROPERTY DEMIR_PSPLIB_INCLUDE)
add_library(demir_fuzz_kernel STATIC ${fuzz_sources} ${psplib_sources})
target_include_directories(demir_fuzz_kernel PUBLIC ${kernel}/include ${PROJECT_BINARY_DIR}/framework/include ${psplib_include})
target_link_libraries(demir_fuzz_kernel PUBLIC demir_fuzz_flags Eigen3::Eigen yaml-cpp protobuf::libprotobuf PkgConfig::ISAL
  PRIVATE Boost::headers)
target_compile_options(demir_fuzz_kernel PRIVATE -fsanitize=fuzzer-no-link)
# codec.cpp includes "proto/demir_wire.pb.h", as laid out in the kernel's build folder. protoc
# is called directly: protobuf_generate() derives the output folder from the .proto's path
# relative to this folder, which for a file outside it is not where the compile looks.
set(fuzz_proto_out ${CMAKE_CURRENT_BINARY_DIR}/proto/proto)
file(MAKE_DIRECTORY ${fuzz_proto_out})
add_custom_command(OUTPUT ${fuzz_proto_out}/demir_wire.pb.cc ${fuzz_proto_out}/demir_wire.pb.h
  COMMAND protobuf::protoc --cpp_out=${fuzz_proto_out} -I ${kernel}/proto ${kernel}/proto/demir_wire.proto
  DEPENDS ${kernel}/proto/demir_wire.proto protobuf::protoc
  COMMENT "protoc demir_wire.proto (fuzz build)")
target_sources(demir_fuzz_kernel PRIVATE ${fuzz_proto_out}/demir_wire.pb.cc)
target_include_directories(demir_fuzz_kernel PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/proto)
demir_warnings(demir_fuzz_kernel)

# One libFuzzer binary per decoder: fuzz_<name> from fuzz_<name>.cpp.
foreach(name protocol frame config psplib)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE demir_fuzz_kernel Boost::headers)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  demir_warnings(fuzz_${name})
endforeach()

# A config's relative `mission:` path is resolved against its own folder: naming the input as if
# it were in configs/ lets the fuzzer reach real missions (../missions/warmup.yaml), wherever it runs.
target_compile_definitions(fuzz_config PRIVATE DEMIR_FUZZ_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

# Writes valid encoded messages and frames: the seed corpora of fuzz_protocol and fuzz_frame.
add_executable(fuzz_seed_corpus seed_corpus.cpp)
target_link_libraries(fuzz_seed_corpus PRIVATE demir_fuzz_kernel)
demir_warnings(fuzz_seed_corpus)
