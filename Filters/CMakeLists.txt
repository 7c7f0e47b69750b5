# The VTK module Faithful::Filters: thin adapters between vtkPolyData and the cores.
set(classes
  vtkLipschitzChewMesher
  vtkNoisyCurveReconstruction)

vtk_module_add_module(Faithful::Filters
  CLASSES ${classes})
vtk_module_link(Faithful::Filters PRIVATE Faithful::Core)
