# Unit tests of the VTK-free cores.
find_package(GTest REQUIRED)
add_executable(FaithfulCoreTests
  TestCenterPoints.cxx
  TestNNCrust.cxx
  TestCurveReconstruction.cxx
  TestChewMesher.cxx
  TestRefinementEngine.cxx
  TestTriangleMesh.cxx
  TestHullTree2.cxx
  TestPiecewiseSmoothComplex.cxx
  TestDelPSC.cxx
  TestSurfaceReconstruction.cxx
  TestWatertightSurface.cxx
  TestInputChecks.cxx
  TestSampleFit.cxx)
target_include_directories(FaithfulCoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
target_compile_definitions(FaithfulCoreTests PRIVATE "FAITHFUL_TEST_DATA_DIR=\"${FAITHFUL_TEST_DATA_DIR}\"")
# The engine test instantiates the CGAL refinement engine itself.
target_link_libraries(FaithfulCoreTests PRIVATE Faithful::Core CGAL::CGAL GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(FaithfulCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)
