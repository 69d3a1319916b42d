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
