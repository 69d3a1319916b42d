# One library for every stage. Each stage folder's sources are collected by folder, so a stage
# is added by creating its folder and listing it here.
set(planemesh_stage_dirs core predicates delaunay io domain discretize recover regions repair
    quality refine improve renumber pipeline)
set(planemesh_sources "")
foreach(dir IN LISTS planemesh_stage_dirs)
  file(GLOB stage_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
  list(APPEND planemesh_sources ${stage_sources})
endforeach()

find_package(nlohmann_json 3 REQUIRED)

add_library(planemesh ${planemesh_sources})
add_library(planemesh::planemesh ALIAS planemesh)
target_include_directories(planemesh
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(planemesh PUBLIC cxx_std_20)
target_link_libraries(planemesh PRIVATE $<BUILD_INTERFACE:planemesh_flags>)
target_link_libraries(planemesh PRIVATE nlohmann_json::nlohmann_json)
# Exact predicates rely on IEEE double rounding of every operation: no contraction into FMA.
target_compile_options(planemesh PRIVATE -ffp-contract=off)
