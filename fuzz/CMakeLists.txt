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

# The same input must reach the same coverage in every run and every build, or the inputs libFuzzer
# derives from a seed differ from one run to the next and from one machine to another, and so may
# the verdict of a fixed-count run (scripts/fuzz.sh --runs, which test.sh runs). Three parts of the
# instrumentation make coverage depend on where the program, its stack and its heap were loaded,
# which address space layout randomisation changes at every start:
# - UBSan's vptr check looks the object's vtable address up in a small cache, hit or miss;
# - UBSan's pointer-overflow check compares addresses as integers, and libFuzzer keeps the
#   operands of integer comparisons (-fsanitize=fuzzer traces them) to write into inputs;
# - stack-depth tracking makes each maximum depth in bytes a feature, and ASan's frames, aligned to
#   32 bytes, give two depths for one call chain depending on where the stack starts.
# They are left out of the instrumented code, the library and the fuzz targets, so that in test.sh's
# sanitizer build the tests have them in their own code only; every other check stays. The
# options must come after the -fsanitize=undefined of planemesh_flags (PLANEMESH_SANITIZE): an
# interface target linked after it puts them there.
option(PLANEMESH_FUZZ_REPRODUCIBLE
       "Leave out the instrumentation whose coverage depends on load addresses" ON)
add_library(planemesh_fuzz_flags INTERFACE)
if(PLANEMESH_FUZZ_REPRODUCIBLE)
  target_compile_options(planemesh_fuzz_flags INTERFACE -fno-sanitize-coverage=stack-depth)
  if(PLANEMESH_FUZZ_SANITIZE OR PLANEMESH_SANITIZE)
    target_compile_options(planemesh_fuzz_flags INTERFACE -fno-sanitize=vptr,pointer-overflow)
  endif()
endif()
target_link_libraries(planemesh PRIVATE $<BUILD_INTERFACE:planemesh_fuzz_flags>)

set(planemesh_fuzz_targets fuzz_node fuzz_poly fuzz_ele_edge fuzz_domain_json fuzz_geo
                           fuzz_msh fuzz_pipeline)
foreach(target IN LISTS planemesh_fuzz_targets)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE planemesh::planemesh planemesh_flags
                                          planemesh_fuzz_flags)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${planemesh_fuzz_sanitize_options}
                                           -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${planemesh_fuzz_sanitize_options})
endforeach()
