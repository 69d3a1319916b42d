# Benchmarks. They print figures; they are not tests. The product never depends on CGAL: the
# CGAL peers are built here only, and only when CGAL is found (run_delaunay.sh and run_refine.sh
# install it).

add_executable(make_points make_points.cpp)
target_link_libraries(make_points PRIVATE planemesh_flags)

add_executable(make_star_polygons make_star_polygons.cpp)
target_link_libraries(make_star_polygons PRIVATE planemesh_flags)

add_executable(mesh_quality mesh_quality.cpp)
target_link_libraries(mesh_quality PRIVATE planemesh planemesh_flags)

add_executable(bench_domain bench_domain.cpp)
target_link_libraries(bench_domain PRIVATE planemesh planemesh_flags)

add_executable(bench_renumber bench_renumber.cpp)
target_link_libraries(bench_renumber PRIVATE planemesh planemesh_flags)

# It builds its mesh with the Delaunay stage's point inserter, a private header.
add_executable(bench_improve bench_improve.cpp)
target_include_directories(bench_improve PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_improve PRIVATE planemesh planemesh_flags)

find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(bench_delaunay bench_delaunay.cpp)
  target_link_libraries(bench_delaunay PRIVATE planemesh CGAL::CGAL planemesh_flags)

  add_executable(cgal_triangulate_file cgal_triangulate_file.cpp)
  target_link_libraries(cgal_triangulate_file PRIVATE CGAL::CGAL planemesh_flags)

  add_executable(bench_constrained bench_constrained.cpp)
  target_link_libraries(bench_constrained PRIVATE planemesh CGAL::CGAL planemesh_flags)

  add_executable(cgal_refine_file cgal_refine_file.cpp)
  target_link_libraries(cgal_refine_file PRIVATE planemesh CGAL::CGAL planemesh_flags)
else()
  message(STATUS "CGAL not found: the benchmarks against CGAL are not built")
endif()

# Google Benchmark micro-benchmarks of the exact predicates.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench_predicates.cpp")
  find_package(benchmark REQUIRED)
  add_executable(bench_predicates bench_predicates.cpp)
  target_include_directories(bench_predicates PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(bench_predicates PRIVATE planemesh benchmark::benchmark_main
                                                 planemesh_flags)
endif()
