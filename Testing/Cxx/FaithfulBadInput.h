// SPDX-License-Identifier: GPL-3.0-or-later
// What the bad-input tests of every filter share: run a filter with the messages it emits
// caught, expect an error (with an empty output) or a warning, and small broken inputs.
#pragma once

#include "FaithfulTestData.h"

#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <functional>
#include <iostream>
#include <string>

namespace faithful_test
{
struct Outcome
{
  std::string Errors;
  std::string Warnings;
  vtkIdType Points = 0;
  vtkIdType Triangles = 0;
};

template <class Filter>
Outcome RunCaught(const std::function<void(Filter*)>& setup)
{
  vtkNew<Filter> filter;
  vtkNew<MessageObserver> observer;
  observer->Watch(filter);
  observer->Watch(filter->GetExecutive());
  setup(filter);
  filter->Update();
  return { observer->Errors, observer->Warnings, filter->GetOutput()->GetNumberOfPoints(),
    filter->GetOutput()->GetNumberOfPolys() };
}

/// Counts and prints failed expectations.
class Expectations
{
public:
  void Expect(bool condition, const std::string& what, const Outcome& o)
  {
    if (!condition)
    {
      ++this->Failures;
      std::cerr << "FAILED: " << what << "\n  errors: " << o.Errors << "\n  warnings: " << o.Warnings << "\n";
    }
  }
  /// An error that mentions keyword, and an empty output.
  template <class Filter>
  void ExpectRejected(const std::string& what, const std::string& keyword, const std::function<void(Filter*)>& setup)
  {
    const Outcome o = RunCaught<Filter>(setup);
    this->Expect(o.Errors.find(keyword) != std::string::npos, what + ": error mentions '" + keyword + "'", o);
    this->Expect(o.Points == 0 && o.Triangles == 0, what + ": output is empty", o);
  }
  int Failures = 0;
};

/// The tetrahedron (0,0,0), (s,0,0), (0,s,0), (0,0,s), oriented outward; open: without
/// its last face.
inline vtkSmartPointer<vtkPolyData> Tetrahedron(bool closed, double scale = 1.0)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(scale, 0, 0);
  points->InsertNextPoint(0, scale, 0);
  points->InsertNextPoint(0, 0, scale);
  vtkNew<vtkCellArray> polys;
  const vtkIdType faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  for (int f = 0; f < (closed ? 4 : 3); ++f)
  {
    polys->InsertNextCell(3, faces[f]);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

/// Two interpenetrating tetrahedra: a self-intersecting mesh.
inline vtkSmartPointer<vtkPolyData> CrossingTetrahedra()
{
  auto data = Tetrahedron(true);
  const vtkIdType offset = data->GetNumberOfPoints();
  for (int i = 0; i < 4; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    data->GetPoints()->InsertNextPoint(p[0] + 0.3, p[1] + 0.2, p[2] + 0.1);
  }
  const vtkIdType faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  for (const auto& f : faces)
  {
    const vtkIdType shifted[3] = { f[0] + offset, f[1] + offset, f[2] + offset };
    data->GetPolys()->InsertNextCell(3, shifted);
  }
  return data;
}

/// The tetrahedron with a fin: a fifth point and a triangle on the edge (0, 1), which then
/// has three triangles.
inline vtkSmartPointer<vtkPolyData> TetrahedronWithFin()
{
  auto data = Tetrahedron(true);
  data->GetPoints()->InsertNextPoint(0.5, -0.5, -0.5);
  const vtkIdType fin[3] = { 0, 1, 4 };
  data->GetPolys()->InsertNextCell(3, fin);
  return data;
}
} // namespace faithful_test
