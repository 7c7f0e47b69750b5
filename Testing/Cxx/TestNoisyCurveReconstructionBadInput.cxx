// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input: a clear error (or warning) and an empty output, never a crash or a hang.
#include "FaithfulTestData.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkNoisyCurveReconstruction.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>

namespace
{
vtkSmartPointer<vtkPolyData> Circle(int n, double radius, double noise, double z = 0.0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * M_PI * i / n;
    const double r = radius * (1.0 + noise * std::sin(7919.0 * i));
    points->InsertNextPoint(r * std::cos(t), r * std::sin(t), z);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  return data;
}

struct Outcome
{
  std::string Errors;
  std::string Warnings;
  vtkIdType CurvePoints = 0;
  vtkIdType Curves = 0;
  vtkIdType Centers = 0;
};

/// Every case runs twice: with EstimateAllCenters on and off (the default).
bool estimateAllCenters = true;

Outcome Run(vtkPolyData* input, const std::function<void(vtkNoisyCurveReconstruction*)>& setup = nullptr)
{
  vtkNew<vtkNoisyCurveReconstruction> filter;
  filter->SetEstimateAllCenters(estimateAllCenters);
  vtkNew<faithful_test::MessageObserver> observer;
  observer->Watch(filter);
  observer->Watch(filter->GetExecutive());
  filter->SetInputData(input);
  if (setup)
  {
    setup(filter);
  }
  filter->Update();
  return { observer->Errors, observer->Warnings, filter->GetOutput(0)->GetNumberOfPoints(),
    filter->GetOutput(0)->GetNumberOfLines(), filter->GetOutput(1)->GetNumberOfPoints() };
}

int failures = 0;
void Expect(bool condition, const std::string& what, const Outcome& o)
{
  if (!condition)
  {
    ++failures;
    std::cerr << "FAILED" << (estimateAllCenters ? "" : " (EstimateAllCenters off)") << ": " << what << "\n  errors: " << o.Errors << "\n  warnings: " << o.Warnings << "\n";
  }
}

/// An error whose text names the problem, and every output empty.
void ExpectRejected(const std::string& what, vtkPolyData* input, const std::string& keyword)
{
  const Outcome o = Run(input);
  Expect(o.Errors.find(keyword) != std::string::npos, what + ": error mentions '" + keyword + "'", o);
  Expect(o.CurvePoints == 0 && o.Centers == 0, what + ": outputs are empty", o);
}


void RunEveryCase()
{
  {
    vtkNew<vtkPolyData> empty;
    ExpectRejected("empty input", empty, "no points");
  }
  ExpectRejected("too few points", Circle(5, 1.0, 0.0), "at least");
  {
    auto input = Circle(200, 1.0, 0.0);
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      input->GetPoints()->SetPoint(i, 3.0, 4.0, 0.0);
    }
    ExpectRejected("all-duplicate points", input, "coincide");
  }
  {
    auto input = Circle(200, 1.0, 0.0);
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      input->GetPoints()->SetPoint(i, 3.0 + i % 6, 4.0 + (i % 6) * (i % 6), 0.0);
    }
    ExpectRejected("few distinct points", input, "distinct");
  }
  {
    auto input = Circle(200, 1.0, 0.01);
    input->GetPoints()->SetPoint(17, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    ExpectRejected("NaN coordinate", input, "NaN");
  }
  {
    auto input = Circle(200, 1.0, 0.01);
    input->GetPoints()->SetPoint(3, 0.0, std::numeric_limits<double>::infinity(), 0.0);
    ExpectRejected("infinite coordinate", input, "infinite");
  }
  {
    auto input = Circle(200, 1.0, 0.0);
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      input->GetPoints()->SetPoint(i, 0.5 * i, 2.0 * i - 3.0, 0.0);
    }
    ExpectRejected("collinear points", input, "collinear");
  }
  {
    auto input = Circle(400, 1.0, 0.01);
    input->GetPoints()->SetPoint(10, 1.0, 0.0, 0.05);
    const Outcome o = Run(input);
    Expect(o.Errors.find("not planar") != std::string::npos && o.Errors.find("0.049") != std::string::npos,
      "non-planar points: error gives the measured deviation (0.0496 from the fitted plane)", o);
    Expect(o.CurvePoints == 0, "non-planar points: empty output", o);
  }
  {
    // Non-vertex cells: a warning, and the points are still used.
    auto input = Circle(2000, 1.0, 0.003);
    vtkNew<vtkCellArray> lines;
    vtkIdType ids[2] = { 0, 1 };
    lines->InsertNextCell(2, ids);
    input->SetLines(lines);
    const Outcome o = Run(input);
    Expect(o.Warnings.find("not vertices") != std::string::npos, "non-vertex cells: warning", o);
    Expect(o.Errors.empty() && o.Curves == 1, "non-vertex cells: the curve is still reconstructed", o);
  }
  for (const double magnitude : { 1e9, 1e-9 })
  {
    // Huge and tiny coordinates: not an error, the same curve (the output is
    // scale-invariant; a far offset is handled by working relative to each sample).
    auto input = Circle(2000, magnitude, 0.003);
    const Outcome o = Run(input);
    Expect(o.Errors.empty() && o.Curves == 1, "magnitude " + std::to_string(magnitude) + ": one curve", o);
    auto offset = Circle(2000, 1.0, 0.003);
    for (vtkIdType i = 0; i < offset->GetNumberOfPoints(); ++i)
    {
      double p[3];
      offset->GetPoint(i, p);
      offset->GetPoints()->SetPoint(i, p[0] + 1e6, p[1] - 1e6, 0.0);
    }
    const Outcome f = Run(offset);
    Expect(f.Errors.empty() && f.Curves == 1, "curve of size 1 at 1e6 from the origin: one curve", f);
  }
  {
    // Abort: a warning, empty outputs, and no hang.
    auto input = Circle(20000, 1.0, 0.003);
    vtkNew<vtkCallbackCommand> abort;
    abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    });
    const Outcome o =
      Run(input, [&](vtkNoisyCurveReconstruction* f) { f->AddObserver(vtkCommand::ProgressEvent, abort); });
    Expect(o.CurvePoints == 0, "aborted: empty output", o);
  }
}
} // namespace

int TestNoisyCurveReconstructionBadInput(int, char*[])
{
  for (const bool all : { true, false })
  {
    estimateAllCenters = all;
    RunEveryCase();
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
