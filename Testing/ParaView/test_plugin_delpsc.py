# SPDX-License-Identifier: GPL-3.0-or-later
"""FaithfulPlugin in pvbatch: the DelPSC mesher on ParaView's Box source (quads, sharp edges)
and on a capped Cylinder.

    pvbatch test_plugin_delpsc.py /path/to/FaithfulPlugin.so

Checks: the mesh is a closed manifold with Euler characteristic 2 and the disk condition
everywhere (field data), the curves port has one polyline per curve, the balls port a Radius
no larger than lambda. No rendering. Exits 0 on success, 1 with a message otherwise.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from plugin_test import check, load_plugin, run  # noqa: E402


def check_outputs(mesher, curves_expected, what):
    from paraview.simple import servermanager
    mesh = servermanager.Fetch(mesher, idx=0)
    check(mesh is not None and mesh.GetNumberOfPolys() > 0, "%s: no triangles" % what)
    value = lambda name: mesh.GetFieldData().GetArray(name).GetValue(0)
    check(value("ClosedManifold") == 1.0, "%s: not a closed manifold" % what)
    check(value("EulerCharacteristic") == 2.0, "%s: Euler characteristic %g" % (what, value("EulerCharacteristic")))
    check(value("DiskConditionViolations") == 0.0, "%s: disk condition fails" % what)
    check(value("NumberOfCurves") == curves_expected, "%s: %g curves" % (what, value("NumberOfCurves")))
    check(mesh.GetCellData().GetArray("PatchId") is not None, "%s: no PatchId" % what)
    mesher.UpdatePipeline()
    curves = servermanager.Fetch(mesher, idx=1)
    check(curves.GetNumberOfLines() == curves_expected, "%s: %d polylines" % (what, curves.GetNumberOfLines()))
    balls = servermanager.Fetch(mesher, idx=2)
    radius = balls.GetPointData().GetArray("Radius")
    check(radius is not None and radius.GetRange()[1] <= value("Lambda") * (1 + 1e-9), "%s: balls" % what)
    return mesh.GetNumberOfPoints(), balls.GetNumberOfPoints()


def main(argv):
    if len(argv) < 2:
        sys.stderr.write("usage: pvbatch %s /path/to/FaithfulPlugin.so\n" % argv[0])
        return 2
    from paraview.simple import Box, Cylinder

    namespace = globals()
    load_plugin(argv, namespace, ("DelPSCMesher",))
    box = Box(registrationName="Box")
    on_box = namespace["DelPSCMesher"](registrationName="DelPSCBox", Input=box)
    points, balls = check_outputs(on_box, 12, "box")
    cylinder = Cylinder(registrationName="Cylinder", Resolution=48, Capping=1)
    on_cylinder = namespace["DelPSCMesher"](registrationName="DelPSCCylinder", Input=cylinder)
    points2, balls2 = check_outputs(on_cylinder, 2, "cylinder")
    print("FaithfulPlugin: DelPSC box %d points (%d balls), cylinder %d points (%d balls)"
          % (points, balls, points2, balls2))
    return 0


if __name__ == "__main__":
    run(main)
