# Faithful: provably faithful reconstruction and meshing filters for VTK and ParaView.
cmake_minimum_required(VERSION 3.16...3.25)
project(Faithful VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# A plugin must be a shared library, and the Python extension links the module.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(FAITHFUL_BUILD_TESTING "Build the tests (GoogleTest, VTK, Python, ParaView)" ON)
option(FAITHFUL_BUILD_BENCHMARKS "Build the benchmarks beside their CGAL peers" ON)
option(FAITHFUL_WRAP_PYTHON "Build the Python package 'faithful'" ON)
option(FAITHFUL_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin FaithfulPlugin (needs ParaView)" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Installed, every library finds its siblings ($ORIGIN) and the Python extension in
# lib/python3/dist-packages/faithful finds lib/ ($ORIGIN/../../..): no LD_LIBRARY_PATH.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../../..")

find_program(FAITHFUL_CCACHE ccache)
if (FAITHFUL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FAITHFUL_CCACHE}")
endif ()

set(faithful_vtk_components CommonCore CommonDataModel CommonExecutionModel CommonMisc
  FiltersCore FiltersGeneral IOXML IOLegacy)
if (FAITHFUL_BUILD_PARAVIEW_PLUGIN)
  # ParaView brings its own VTK; the module must be built against that one.
  find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager)
  set(faithful_vtk_components "")
endif ()
find_package(VTK REQUIRED COMPONENTS ${faithful_vtk_components} OPTIONAL_COMPONENTS
  RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle TestingRendering
  IOImage FiltersSources ${faithful_python_components})
if (FAITHFUL_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
endif ()
message(STATUS "Faithful: VTK ${VTK_VERSION}")

find_package(CGAL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB QUIET)
find_package(Threads REQUIRED)

set(FAITHFUL_PYTHON_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
set(FAITHFUL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/faithful")

# VTK-free algorithm cores (one library, one folder per algorithm).
add_subdirectory(Filters/Core)

# The VTK module Faithful::Filters.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES Faithful::Filters
  PROVIDES_MODULES faithful_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${faithful_modules}
  INSTALL_EXPORT FaithfulTargets
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/faithful"
  CMAKE_DESTINATION "${FAITHFUL_CMAKE_DIR}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/faithful"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/Faithful"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0")

if (FAITHFUL_WRAP_PYTHON)
  add_subdirectory(module/python)
endif ()
if (FAITHFUL_BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(module/paraview)
endif ()
add_subdirectory(module/cmake)

if (FAITHFUL_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
add_subdirectory(Examples)
