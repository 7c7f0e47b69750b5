#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job on an embedded default: installs what is missing, builds, and reconstructs
# closed curves from a noisy sample the project generates (two ellipses and a flower),
# writing curves.vtp, centers.vtp and curves.png into build-<stack>/examples/; then
# meshes a CSG implicit surface with vtkLipschitzChewMesher: lipschitz_mesh.{vtp,png}; then
# meshes the fandisk CAD model with vtkDelPSCMesher: delpsc_mesh.{vtp,png}; then
# reconstructs a closed surface from a noisy torus sample with vtkCoconeNoisySurface:
# surface.{vtp,png}, surface_centers.vtp.
#   bash Examples/run.sh [a|b]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../module/bootstrap.sh"
faithful_build "${1:-}"
out="$FAITHFUL_BUILD_DIR/examples"
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 \
  "$FAITHFUL_ROOT/Examples/Python/reconstruct_curves.py" --output "$out"
xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 \
  "$FAITHFUL_ROOT/Examples/Python/mesh_lipschitz_surface.py" --output "$out"
xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 \
  "$FAITHFUL_ROOT/Examples/Python/mesh_piecewise_smooth.py" --output "$out"
xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 \
  "$FAITHFUL_ROOT/Examples/Python/reconstruct_surface.py" --output "$out"
