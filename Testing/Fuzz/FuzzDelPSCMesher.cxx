// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: bytes -> triangle mesh (and patch ids on the first byte's say) ->
// MeshPiecewiseSmoothComplex, with a point cap that keeps one run short.
#include "DelPSC/DelPSCMesher.h"
#include "FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  faithful_fuzz::ByteReader reader(data, size);
  faithful::DelPSCParameters parameters;
  const std::uint8_t mode = reader.Byte();
  parameters.FeatureAngle = 10.0 + (mode & 0x7f);
  parameters.MaxNumberOfPoints = 600;
  const faithful::TriangleMesh mesh = reader.Mesh(48, 96);
  std::vector<std::uint32_t> patchIds;
  if (mode & 0x80)
  {
    for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      patchIds.push_back(reader.Index(4));
    }
  }
  faithful_fuzz::RunExpectingOnlyInputErrors(
    [&] { faithful::MeshPiecewiseSmoothComplex(mesh, patchIds, parameters, {}); });
  return 0;
}
