# Benchmarks beside their CGAL peers. Built, never registered with ctest: they take
# minutes and report numbers rather than pass or fail.
add_executable(BenchmarkNoisyCurves BenchmarkNoisyCurves.cxx)
target_include_directories(BenchmarkNoisyCurves PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
target_link_libraries(BenchmarkNoisyCurves PRIVATE FaithfulCore CGAL::CGAL)

add_executable(BenchmarkChewMesher BenchmarkChewMesher.cxx)
target_include_directories(BenchmarkChewMesher PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
target_link_libraries(BenchmarkChewMesher PRIVATE FaithfulCore CGAL::CGAL)
target_compile_definitions(BenchmarkChewMesher PRIVATE "FAITHFUL_TEST_DATA_DIR=\"${FAITHFUL_TEST_DATA_DIR}\"")

add_executable(BenchmarkDelPSC BenchmarkDelPSC.cxx)
target_include_directories(BenchmarkDelPSC PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
target_link_libraries(BenchmarkDelPSC PRIVATE FaithfulCore CGAL::CGAL)
target_compile_definitions(BenchmarkDelPSC PRIVATE "FAITHFUL_TEST_DATA_DIR=\"${FAITHFUL_TEST_DATA_DIR}\"")

add_executable(BenchmarkCocone BenchmarkCocone.cxx)
target_include_directories(BenchmarkCocone PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
target_link_libraries(BenchmarkCocone PRIVATE FaithfulCore CGAL::CGAL)
target_compile_definitions(BenchmarkCocone PRIVATE "FAITHFUL_TEST_DATA_DIR=\"${FAITHFUL_TEST_DATA_DIR}\"")
if (TARGET TBB::tbb)
  # CGAL's Parallel_if_available_tag (jet smoothing, normals, spacing) runs on TBB.
  target_link_libraries(BenchmarkCocone PRIVATE TBB::tbb)
  target_compile_definitions(BenchmarkCocone PRIVATE CGAL_LINKED_WITH_TBB)
endif ()
