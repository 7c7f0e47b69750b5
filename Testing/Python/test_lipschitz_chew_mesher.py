# SPDX-License-Identifier: GPL-3.0-or-later
"""`from faithful import vtkLipschitzChewMesher` in /usr/bin/python3: an implicit torus and a
closed mesh from VTK's sphere source, each a closed manifold of the right Euler characteristic
with Chew's angle bound."""
import sys

from faithful import vtkLipschitzChewMesher
from vtkmodules.vtkCommonDataModel import vtkSuperquadric
from vtkmodules.vtkFiltersSources import vtkSphereSource


def check(mesh, euler, what, failures):
    field = mesh.GetFieldData()
    value = lambda name: field.GetArray(name).GetValue(0)
    if value("ClosedManifold") != 1.0 or value("EulerCharacteristic") != euler:
        failures.append("%s: closed %g, Euler characteristic %g (expected %d)"
                        % (what, value("ClosedManifold"), value("EulerCharacteristic"), euler))
    if value("MinAngle") < 30.0 - 1e-4 or value("MaxSurfaceBallRadius") > value("Epsilon") * (1 + 1e-6):
        failures.append("%s: min angle %g, ball radius %g > epsilon %g"
                        % (what, value("MinAngle"), value("MaxSurfaceBallRadius"), value("Epsilon")))
    if mesh.GetPointData().GetNormals() is None:
        failures.append("%s: no point normals" % what)


def main():
    failures = []
    torus = vtkSuperquadric()  # a torus with round cross-sections
    torus.SetToroidal(1)
    torus.SetThickness(0.4)
    torus.SetPhiRoundness(1.0)
    torus.SetThetaRoundness(1.0)
    mesher = vtkLipschitzChewMesher()
    mesher.SetImplicitFunction(torus)
    mesher.SetBounds(-1.8, 1.8, -1.8, 1.8, -0.8, 0.8)
    mesher.SetEpsilon(0.08)
    mesher.Update()
    check(mesher.GetOutput(), 0, "torus", failures)

    sphere = vtkSphereSource()
    sphere.SetThetaResolution(32)
    sphere.SetPhiResolution(16)
    from_mesh = vtkLipschitzChewMesher()
    from_mesh.SetInputConnection(sphere.GetOutputPort())
    from_mesh.Update()
    check(from_mesh.GetOutput(), 2, "sphere mesh", failures)
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
