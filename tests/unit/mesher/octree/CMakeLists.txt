# tests of mesher/octree
cartwheel_add_test(NAME test_octree
  SOURCES
    test_linear_octree.cpp
    test_overlap.cpp
    test_refine.cpp
  LABELS unit
  LIBRARIES cartwheel::mesher_octree cartwheel::shapes CGAL::CGAL)

# Google Benchmark of the octree build on RM-1 (reports leaves/s and bytes per leaf).
if(CARTWHEEL_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_executable(bench_octree bench_octree.cpp)
  target_link_libraries(bench_octree PRIVATE cartwheel::mesher_octree cartwheel::shapes
                                             benchmark::benchmark)
  target_compile_definitions(bench_octree PRIVATE CARTWHEEL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  cartwheel_target_defaults(bench_octree)
  set_target_properties(bench_octree PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
endif()
