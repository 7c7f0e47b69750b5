// SPDX-License-Identifier: GPL-3.0-or-later
// VTK-style regression testing for polydata outputs: compare with a stored baseline .vtp
// (counts, topology, point positions within a tolerance, named arrays).
//
// Baselines live in Testing/Baseline/<name>.vtp. A missing baseline is a failure.
// To (re)generate baselines deliberately, run the tests with
//   FAITHFUL_REGENERATE_BASELINES=1
// which writes <name>.vtp into Testing/Baseline and still FAILS the test, so that a
// regenerated baseline is always reviewed and committed on purpose.
#pragma once

#include <string>

class vtkPolyData;

namespace faithful_test
{
struct Tolerance
{
  /// Largest point displacement, relative to the baseline's bounding-box diagonal.
  double Position = 1e-6;
  /// Largest difference of a floating-point array value, relative to the array's range.
  double Value = 1e-6;
};

/// 0 when `output` matches the baseline `name`; otherwise prints why and returns 1.
int CompareWithBaseline(vtkPolyData* output, const std::string& name, const Tolerance& tolerance = {});

/// 0 when `a` and `b` agree (same comparison as against a baseline).
int ComparePolyData(vtkPolyData* a, vtkPolyData* b, const Tolerance& tolerance, std::string& why);
} // namespace faithful_test
