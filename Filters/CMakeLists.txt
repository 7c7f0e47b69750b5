# The VTK module Faithful::Filters: thin adapters between vtkPolyData and the cores.
set(classes
  vtkCoconeNoisySurface
  vtkDelPSCMesher
  vtkLipschitzChewMesher
  vtkNoisyCurveReconstruction)

vtk_module_add_module(Faithful::Filters
  CLASSES ${classes}
  # The NaN-refusing set macro of the filters' headers (installed, not a class).
  NOWRAP_HEADERS vtkFaithfulSetGet.h
  # Shared by the mesh-input filters; neither wrapped nor installed.
  SOURCES vtkFaithfulFilterSupport.cxx
  PRIVATE_HEADERS vtkFaithfulFilterSupport.h)
vtk_module_link(Faithful::Filters PRIVATE Faithful::Core)
