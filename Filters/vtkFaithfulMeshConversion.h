// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the filters (not wrapped, not installed): vtkPolyData surfaces to and from the
// cores' TriangleMesh, shared by the mesh-input filters.
#ifndef vtkFaithfulMeshConversion_h
#define vtkFaithfulMeshConversion_h

#include "Common/TriangleMesh.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkPolyData;

namespace faithful
{
namespace vtk
{
/// The input's polygons and strips as triangles (vtkTriangleFilter); its vertices and lines
/// are ignored. cellArray (may be empty): a cell-data array of the input whose first
/// component is returned per triangle in cellValues (polygon ids carried through the
/// triangulation). Returns an empty string on success, else the message for the user.
std::string ToTriangleMesh(vtkPolyData* input, TriangleMesh& mesh, const std::string& cellArray = {},
  std::vector<double>* cellValues = nullptr);

/// Points (double precision) and triangles of a TriangleMesh into output.
void FromTriangleMesh(const TriangleMesh& mesh, vtkPolyData* output);

/// A one-value double array in the output's field data.
void AddFieldValue(vtkPolyData* output, const char* name, double value);
} // namespace vtk
} // namespace faithful

#endif
