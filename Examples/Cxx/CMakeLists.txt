# A downstream project: find_package(Faithful) and link Faithful::Filters.
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=<Faithful install prefix>
cmake_minimum_required(VERSION 3.16...3.25)
project(FaithfulExample LANGUAGES CXX)
find_package(Faithful REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
add_executable(ReconstructCurves ReconstructCurves.cxx)
target_link_libraries(ReconstructCurves PRIVATE Faithful::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS ReconstructCurves MODULES VTK::IOXML)
