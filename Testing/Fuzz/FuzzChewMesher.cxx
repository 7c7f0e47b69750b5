// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: bytes -> triangle mesh -> MeshTriangleSurface, ε chosen by the theorem
// or given (the first byte), a point cap that keeps one run short.
#include "FuzzInput.h"
#include "LipschitzMesher/ChewMesher.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  faithful_fuzz::ByteReader reader(data, size);
  faithful::ChewParameters parameters;
  const std::uint8_t mode = reader.Byte();
  parameters.Epsilon = mode < 128 ? 0.0 : (mode - 127) / 64.0;
  parameters.MaxNumberOfPoints = 600;
  const faithful::TriangleMesh mesh = reader.Mesh(64, 128);
  faithful_fuzz::RunExpectingOnlyInputErrors([&] { faithful::MeshTriangleSurface(mesh, parameters, {}); });
  return 0;
}
