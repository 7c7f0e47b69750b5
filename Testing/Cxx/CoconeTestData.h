// SPDX-License-Identifier: GPL-3.0-or-later
// Inputs of the vtkCoconeNoisySurface tests: the thesis's noise model on analytic shapes
// (Testing/Support) as vtkPolyData, and the checks every test applies to its output.
#pragma once

#include "FaithfulTestData.h"
#include "NoisySurfaceSamples.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace faithful_test
{
/// Points (one vertex cell each) of a point list.
inline vtkSmartPointer<vtkPolyData> PointCloud(const faithful::PointList<3>& list)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  for (const faithful::Vec3& p : list)
  {
    const vtkIdType id = points->InsertNextPoint(p.data());
    verts->InsertNextCell(1, &id);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetVerts(verts);
  return data;
}

/// n samples of the torus (major 1, minor 0.4) with uniform noise along the normal of
/// amplitude `relative` times its diagonal (4.04).
inline vtkSmartPointer<vtkPolyData> NoisyTorus(std::size_t n, double relative, unsigned seed = 2)
{
  const faithful::test::ImplicitShape torus = faithful::test::Torus();
  return PointCloud(faithful::test::SampleSurface(torus, n, relative * 4.04, seed).Noisy);
}
} // namespace faithful_test
