# SPDX-License-Identifier: GPL-3.0-or-later
"""`from faithful import vtkDelPSCMesher` in /usr/bin/python3: VTK's cube (quads) and a
capped cylinder, each a closed manifold with Euler characteristic 2, the disk condition at
every vertex, its feature curves on port 1 and protecting balls on port 2; and an open
disk (a boundary curve only)."""
import sys

from faithful import vtkDelPSCMesher
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkCylinderSource, vtkDiskSource


def check(mesher, euler, closed, curves, what, failures):
    mesh = mesher.GetOutput(0)
    field = mesh.GetFieldData()
    value = lambda name: field.GetArray(name).GetValue(0)
    if value("ClosedManifold") != closed or value("EulerCharacteristic") != euler:
        failures.append("%s: closed %g, Euler characteristic %g (expected %d)"
                        % (what, value("ClosedManifold"), value("EulerCharacteristic"), euler))
    if value("DiskConditionViolations") != 0 or value("NumberOfCurves") != curves:
        failures.append("%s: %g disk violations, %g curves (expected %d)"
                        % (what, value("DiskConditionViolations"), value("NumberOfCurves"), curves))
    if mesh.GetCellData().GetArray("PatchId") is None or mesh.GetPointData().GetNormals() is None:
        failures.append("%s: PatchId or Normals missing" % what)
    if mesher.GetOutput(1).GetNumberOfLines() != curves:
        failures.append("%s: port 1 has %d polylines" % (what, mesher.GetOutput(1).GetNumberOfLines()))
    radius = mesher.GetOutput(2).GetPointData().GetArray("Radius")
    if radius is None or radius.GetRange()[1] > value("Lambda") * (1 + 1e-9):
        failures.append("%s: protecting balls missing or larger than lambda" % what)


def main():
    failures = []
    for source, euler, closed, curves, what in (
            (vtkCubeSource(), 2, 1, 12, "cube"),
            (vtkCylinderSource(), 2, 1, 2, "cylinder"),
            (vtkDiskSource(), 1, 0, 1, "disk")):
        if what == "cylinder":
            source.SetResolution(48)
            source.CappingOn()
        if what == "disk":
            source.SetInnerRadius(0.0)
            source.SetCircumferentialResolution(48)
        mesher = vtkDelPSCMesher()
        mesher.SetInputConnection(source.GetOutputPort())
        mesher.Update()
        check(mesher, euler, closed, curves, what, failures)
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
