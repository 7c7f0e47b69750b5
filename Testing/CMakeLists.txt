# Tests: Core/ (GoogleTest, VTK-free cores), Cxx/ (VTK filter regression tests),
# Python/ (the `faithful` package), ParaView/ (the plugin in pvbatch), Benchmarks/.
set(FAITHFUL_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(FAITHFUL_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Baseline")
set(FAITHFUL_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${FAITHFUL_TEST_OUTPUT_DIR}")

add_subdirectory(Core)
add_subdirectory(Cxx)
if (FAITHFUL_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
if (FAITHFUL_BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(ParaView)
endif ()
if (FAITHFUL_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/CMakeLists.txt")
  add_subdirectory(Benchmarks)
endif ()
