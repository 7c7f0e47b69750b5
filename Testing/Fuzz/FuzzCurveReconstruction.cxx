// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: bytes -> 2D samples -> ReconstructCurves (default parameters, one
// thread: the fuzzer's own parallelism is its processes).
#include "CurveReconstruction/NoisyCurveReconstruction.h"
#include "FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  faithful_fuzz::ByteReader reader(data, size);
  faithful::CurveReconstructionParameters parameters;
  parameters.Estimation.Threads = 1;
  const faithful::PointList<2> samples = reader.Points<2>(400);
  faithful_fuzz::RunExpectingOnlyInputErrors([&] { faithful::ReconstructCurves(samples, parameters); });
  return 0;
}
