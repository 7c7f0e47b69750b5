// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkFaithfulFilterSupport.h"

#include "vtkCellType.h"
#include "vtkDataSet.h"

#include <limits>
#include <sstream>

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkSetGet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

namespace faithful
{
namespace vtk
{
std::string ToTriangleMesh(
  vtkPolyData* input, TriangleMesh& mesh, const std::string& cellArray, std::vector<double>* cellValues)
{
  mesh = TriangleMesh();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the input has no points";
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    return "the input has no polygons or triangle strips: it is not a surface mesh";
  }
  // Every cell's point ids exist before any filter reads them.
  const vtkIdType pointCount = input->GetNumberOfPoints();
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    const vtkIdType* ids = nullptr;
    vtkIdType size = 0;
    for (cells->InitTraversal(); cells->GetNextCell(size, ids);)
    {
      for (vtkIdType k = 0; k < size; ++k)
      {
        if (ids[k] < 0 || ids[k] >= pointCount)
        {
          std::ostringstream message;
          message << "a polygon refers to point " << ids[k] << ", but the input has " << pointCount << " points";
          return message.str();
        }
      }
    }
  }
  vtkDataArray* values = nullptr;
  if (!cellArray.empty())
  {
    vtkAbstractArray* named = input->GetCellData()->GetAbstractArray(cellArray.c_str());
    values = vtkDataArray::SafeDownCast(named);
    const vtkIdType cellCount = input->GetNumberOfCells();
    std::ostringstream message;
    if (!named)
    {
      message << "the input has no cell array named '" << cellArray << "'";
    }
    else if (!values)
    {
      message << "the cell array '" << cellArray << "' holds " << named->GetDataTypeAsString()
              << " values; it must be numeric";
    }
    else if (values->GetNumberOfComponents() != 1)
    {
      message << "the cell array '" << cellArray << "' has " << values->GetNumberOfComponents()
              << " components; it must have one";
    }
    else if (values->GetNumberOfTuples() != cellCount)
    {
      message << "the cell array '" << cellArray << "' has " << values->GetNumberOfTuples()
              << " values for the input's " << cellCount << " cells; it must have one per cell";
    }
    if (!message.str().empty())
    {
      return message.str();
    }
  }
  vtkNew<vtkPolyData> surfaceOnly;
  surfaceOnly->SetPoints(input->GetPoints());
  surfaceOnly->SetPolys(input->GetPolys());
  surfaceOnly->SetStrips(input->GetStrips());
  if (values)
  {
    // Cell data of a vtkPolyData is ordered verts, lines, polys, strips: keep the part of
    // the polygons and strips.
    const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
    const vtkIdType count = input->GetNumberOfPolys() + input->GetNumberOfStrips();
    vtkNew<vtkDoubleArray> copy;
    copy->SetName("FaithfulCellValue");
    copy->SetNumberOfTuples(count);
    for (vtkIdType c = 0; c < count; ++c)
    {
      copy->SetValue(c, values->GetComponent(first + c, 0));
    }
    surfaceOnly->GetCellData()->AddArray(copy);
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surfaceOnly);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  mesh.Points.resize(triangles->GetNumberOfPoints());
  for (vtkIdType i = 0; i < triangles->GetNumberOfPoints(); ++i)
  {
    triangles->GetPoint(i, mesh.Points[i].data());
  }
  vtkDataArray* carried = values ? triangles->GetCellData()->GetArray("FaithfulCellValue") : nullptr;
  if (cellValues)
  {
    cellValues->clear();
  }
  const vtkIdType* ids = nullptr;
  vtkIdType count = 0;
  vtkIdType cell = 0;
  vtkCellArray* polys = triangles->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++cell)
  {
    if (count == 3)
    {
      mesh.Triangles.push_back({ static_cast<std::uint32_t>(ids[0]), static_cast<std::uint32_t>(ids[1]),
        static_cast<std::uint32_t>(ids[2]) });
      if (carried && cellValues)
      {
        cellValues->push_back(carried->GetComponent(cell, 0));
      }
    }
  }
  if (mesh.Triangles.empty())
  {
    return "the input's polygons give no triangles";
  }
  return {};
}

void FromTriangleMesh(const TriangleMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.Triangles.size()), 3 * static_cast<vtkIdType>(mesh.Triangles.size()));
  for (const Triangle& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
}

bool RunCore(vtkObject* self, const std::function<void()>& work)
{
  try
  {
    work();
    return true;
  }
  catch (const faithful::Aborted&)
  {
    vtkWarningWithObjectMacro(self, "Aborted: the output is empty.");
  }
  catch (const faithful::InputError& e)
  {
    vtkErrorWithObjectMacro(self, << e.Message);
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(self, "The core failed: " << e.what());
  }
  return false;
}

void ReportWarnings(vtkObject* self, const std::vector<std::string>& warnings)
{
  for (const std::string& warning : warnings)
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
}

void AddFieldValue(vtkPolyData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  output->GetFieldData()->AddArray(array);
}
std::string CheckSampleCount(vtkDataSet* input, vtkIdType minimum, const std::string& what)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::ostringstream message;
  if (n < minimum)
  {
    message << "The input has " << n << " points; " << what << " needs at least " << minimum << " samples.";
  }
  else if (n >= static_cast<vtkIdType>(std::numeric_limits<std::uint32_t>::max()))
  {
    message << "The input has " << n << " points, more than this filter indexes.";
  }
  return message.str();
}

void WarnIgnoredCells(vtkObject* self, vtkDataSet* input)
{
  vtkIdType others = 0;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    others += (type == VTK_VERTEX || type == VTK_POLY_VERTEX || type == VTK_EMPTY_CELL) ? 0 : 1;
  }
  if (others > 0)
  {
    vtkWarningWithObjectMacro(self, "The input has " << others
                                                     << " cells that are not vertices; they are ignored and "
                                                        "every point is used as a sample.");
  }
}
} // namespace vtk
} // namespace faithful
