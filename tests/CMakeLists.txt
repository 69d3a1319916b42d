find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read the shared corpus or run the independent mesh checker find them here; they
# skip with a message when the folder is absent.
get_filename_component(planemesh_shared_dir "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

add_library(planemesh_test_support STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
target_include_directories(planemesh_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                         ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(planemesh_test_support PUBLIC planemesh GTest::gtest planemesh_flags)
target_compile_definitions(planemesh_test_support PUBLIC
  PLANEMESH_SHARED_DIR="${planemesh_shared_dir}"
  PLANEMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLANEMESH_CLI_PATH="$<TARGET_FILE:planemesh_cli>")

# One executable per test file, so a failing or slow file is easy to run alone.
file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp"
                                         "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
foreach(source IN LISTS test_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE planemesh_test_support GTest::gtest_main)
  add_dependencies(${name} planemesh_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The parser of --triangle-switches lives in the command-line tool; its test compiles it in.
if(TARGET test_triangle_switches)
  target_sources(test_triangle_switches PRIVATE ${PROJECT_SOURCE_DIR}/cli/triangle_switches.cpp
                                                ${PROJECT_SOURCE_DIR}/cli/arguments.cpp)
  target_include_directories(test_triangle_switches PRIVATE ${PROJECT_SOURCE_DIR}/cli)
endif()

find_library(GMP_LIBRARY gmp)
find_library(GMPXX_LIBRARY gmpxx)
find_path(GMP_INCLUDE_DIR gmpxx.h)
if(TARGET test_predicates)
  target_link_libraries(test_predicates PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
  target_include_directories(test_predicates PRIVATE ${GMP_INCLUDE_DIR})
endif()

# The statistics tests read the JSON reports back.
find_package(nlohmann_json 3 REQUIRED)
foreach(target IN ITEMS test_stats_json test_cli_formats)
  if(TARGET ${target})
    target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)
  endif()
endforeach()

# Every fuzz target also builds with the suite's compiler, without libFuzzer, into a replay of its
# seed corpus and regression inputs (fuzz/replay_main.cpp), so that a fixed finding stays fixed
# in the Release and sanitizer builds. The pipeline target reads its input through
# FuzzedDataProvider.h, a header-only part of clang's runtime (Debian: libclang-rt-dev). For gcc
# the header alone is copied out of clang's resource directory: that directory also holds clang's
# own <stddef.h> and intrinsics headers, which must not shadow gcc's.
include(CheckIncludeFileCXX)
check_include_file_cxx(fuzzer/FuzzedDataProvider.h planemesh_compiler_has_fuzzed_data_provider)
set(planemesh_fuzzed_data_provider_dir "")
if(NOT planemesh_compiler_has_fuzzed_data_provider)
  file(GLOB planemesh_clang_resource_includes "/usr/lib/llvm-*/lib/clang/*/include")
  find_file(PLANEMESH_FUZZED_DATA_PROVIDER fuzzer/FuzzedDataProvider.h
            HINTS ${planemesh_clang_resource_includes})
  if(PLANEMESH_FUZZED_DATA_PROVIDER)
    set(planemesh_fuzzed_data_provider_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzzed_data_provider)
    configure_file(${PLANEMESH_FUZZED_DATA_PROVIDER}
                   ${planemesh_fuzzed_data_provider_dir}/fuzzer/FuzzedDataProvider.h COPYONLY)
  endif()
endif()
set(planemesh_fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)
set(planemesh_fuzz_replayed node poly ele_edge domain_json geo msh pipeline)
# Each replay reads its folders when it runs, so a new regression input needs no new CMake run;
# a folder of seeds or findings for a target without a replay would go untested.
file(GLOB planemesh_fuzz_input_dirs LIST_DIRECTORIES true RELATIVE ${planemesh_fuzz_dir}
     ${planemesh_fuzz_dir}/corpus/* ${planemesh_fuzz_dir}/regressions/*)
foreach(dir IN LISTS planemesh_fuzz_input_dirs)
  get_filename_component(input_target ${dir} NAME)
  if(IS_DIRECTORY ${planemesh_fuzz_dir}/${dir}
     AND NOT input_target IN_LIST planemesh_fuzz_replayed)
    message(FATAL_ERROR "fuzz/${dir} holds inputs of a target no fuzz_replay_ test replays: "
                        "add ${input_target} to planemesh_fuzz_replayed in tests/CMakeLists.txt")
  endif()
endforeach()
foreach(target IN LISTS planemesh_fuzz_replayed)
  set(name fuzz_replay_${target})
  if(target STREQUAL "pipeline" AND NOT planemesh_compiler_has_fuzzed_data_provider
     AND NOT planemesh_fuzzed_data_provider_dir)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo
             "skipped: fuzzer/FuzzedDataProvider.h not found (Debian: libclang-rt-dev)")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "^skipped:")
    continue()
  endif()
  add_executable(${name} ${planemesh_fuzz_dir}/replay_main.cpp
                         ${planemesh_fuzz_dir}/fuzz_${target}.cpp)
  target_link_libraries(${name} PRIVATE planemesh planemesh_flags)
  if(target STREQUAL "pipeline" AND planemesh_fuzzed_data_provider_dir)
    target_include_directories(${name} SYSTEM PRIVATE ${planemesh_fuzzed_data_provider_dir})
  endif()
  add_test(NAME ${name} COMMAND ${name} ${planemesh_fuzz_dir} ${target})
  # A crash or a hang fails the test: the replay ends an input after 30 s (replay_main.cpp) and
  # names it; past 120 s CTest ends the whole replay, which takes seconds in the sanitizer build.
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endforeach()

# Packaging: examples/library built with find_package against this build installed into a fresh
# prefix, and a project that embeds the source tree with add_subdirectory (tests/package/).
set(planemesh_package_dir ${CMAKE_CURRENT_SOURCE_DIR}/package)
if(PLANEMESH_INSTALL)
  add_test(NAME package_find_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package/find_package
                   -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DBUILD_TYPE=$<CONFIG> -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DBINDIR=${CMAKE_INSTALL_BINDIR}
                   -P ${planemesh_package_dir}/install_consumer.cmake)
  set_tests_properties(package_find_package PROPERTIES TIMEOUT 300)
endif()
add_test(NAME package_add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package/add_subdirectory
                 -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${planemesh_package_dir}/subdirectory_consumer.cmake)
set_tests_properties(package_add_subdirectory PROPERTIES TIMEOUT 300)
