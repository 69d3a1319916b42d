# libFuzzer targets: one per reader, and one that runs the whole pipeline on small domains built
# from the fuzzer's bytes. Only clang ships libFuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR
    "PLANEMESH_BUILD_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Off for long runs: the optimised library without sanitizers executes several times as many
# inputs, with the mesh checks of the pipeline target as the oracle.
option(PLANEMESH_FUZZ_SANITIZE "Build the fuzz targets with AddressSanitizer and UBSan" ON)
if(PLANEMESH_FUZZ_SANITIZE)
  set(planemesh_fuzz_sanitizers address,undefined)
  set(planemesh_fuzz_sanitize_options -fsanitize=address,undefined -fno-sanitize-recover=undefined)
else()
  set(planemesh_fuzz_sanitize_options "")
endif()

# The library gets the coverage instrumentation and the sanitizers but not libFuzzer's main(),
# so that the fuzzer is guided by the branches of the readers and stages, not just of the
# harness. UndefinedBehaviorSanitizer must abort instead of printing and going on: a report
# that does not stop the run is not seen as a finding by the fuzzer.
target_compile_options(planemesh PRIVATE -fsanitize=fuzzer-no-link
                                         ${planemesh_fuzz_sanitize_options} -fno-omit-frame-pointer)
# Whatever else links the instrumented library (the CLI, the tests) needs the sanitizer runtimes.
if(PLANEMESH_FUZZ_SANITIZE)
  target_link_options(planemesh INTERFACE -fsanitize=${planemesh_fuzz_sanitizers})
endif()

set(planemesh_fuzz_targets fuzz_node fuzz_poly fuzz_ele_edge fuzz_domain_json fuzz_geo
                           fuzz_msh fuzz_pipeline)
foreach(target IN LISTS planemesh_fuzz_targets)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE planemesh::planemesh planemesh_flags)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${planemesh_fuzz_sanitize_options}
                                           -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${planemesh_fuzz_sanitize_options})
endforeach()
