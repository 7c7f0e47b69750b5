# VTK filter tests: regression against stored baselines, bad input, invariance.
add_library(FaithfulTestSupport STATIC FaithfulRegression.cxx)
target_link_libraries(FaithfulTestSupport PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(FaithfulTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(FaithfulTestSupport PUBLIC
  "FAITHFUL_BASELINE_DIR=\"${FAITHFUL_BASELINE_DIR}\""
  "FAITHFUL_TEST_DATA_DIR=\"${FAITHFUL_TEST_DATA_DIR}\"")

set(faithful_vtk_tests
  TestCoconeNoisySurface
  TestCoconeNoisySurfaceBadInput
  TestCoconeNoisySurfaceInvariance
  TestDelPSCMesher
  TestDelPSCMesherBadInput
  TestDelPSCMesherInvariance
  TestLipschitzChewMesher
  TestLipschitzChewMesherBadInput
  TestLipschitzChewMesherInvariance
  TestNoisyCurveReconstruction
  TestNoisyCurveReconstructionBadInput
  TestNoisyCurveReconstructionInvariance)
list(TRANSFORM faithful_vtk_tests APPEND ".cxx" OUTPUT_VARIABLE faithful_vtk_test_files)
create_test_sourcelist(faithful_vtk_test_sources FaithfulFiltersCxxTests.cxx ${faithful_vtk_test_files})
add_executable(FaithfulFiltersCxxTests ${faithful_vtk_test_sources})
# Faithful::Core for its mesh checks (topology, self-intersections) on the outputs.
target_link_libraries(FaithfulFiltersCxxTests PRIVATE Faithful::Filters Faithful::Core FaithfulTestSupport
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::CommonTransforms)
target_include_directories(FaithfulFiltersCxxTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Support")
vtk_module_autoinit(TARGETS FaithfulFiltersCxxTests MODULES Faithful::Filters VTK::IOXML)
foreach (test IN LISTS faithful_vtk_tests)
  add_test(NAME "Filters.${test}" COMMAND FaithfulFiltersCxxTests ${test})
  set_tests_properties("Filters.${test}" PROPERTIES TIMEOUT 600 LABELS "Filters")
endforeach ()
