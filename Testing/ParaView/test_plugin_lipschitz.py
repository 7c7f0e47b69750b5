# SPDX-License-Identifier: GPL-3.0-or-later
"""FaithfulPlugin in pvbatch: Chew's mesher on a sphere, as a source (implicit Sphere
function) and as a filter (on ParaView's Sphere source).

    pvbatch test_plugin_lipschitz.py /path/to/FaithfulPlugin.so

Checks: each output is a closed manifold with Euler characteristic 2 (field data), every
point within the certificate's Hausdorff bound (source) or 1% (filter) of the unit sphere,
angles at least 30 degrees. No rendering. Exits 0 on success, 1 with a message otherwise.
"""
import builtins
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from plugin_test import check, load_plugin, run  # noqa: E402


def check_mesh(mesh, what, tolerance=None):
    check(mesh is not None and mesh.GetNumberOfPolys() > 0, "%s: no triangles" % what)
    field = mesh.GetFieldData()
    value = lambda name: field.GetArray(name).GetValue(0)
    check(value("ClosedManifold") == 1.0, "%s: not a closed manifold" % what)
    check(value("EulerCharacteristic") == 2.0, "%s: Euler characteristic %g" % (what, value("EulerCharacteristic")))
    check(value("MinAngle") >= 30.0 - 1e-4, "%s: min angle %g" % (what, value("MinAngle")))
    bound = value("HausdorffBound") if tolerance is None else tolerance
    worst = 0.0
    for i in range(mesh.GetNumberOfPoints()):
        x, y, z = mesh.GetPoint(i)
        worst = builtins.max(worst, builtins.abs(math.sqrt(x * x + y * y + z * z) - 1.0))
    check(worst <= bound, "%s: a vertex is %g from the sphere (bound %g)" % (what, worst, bound))
    return mesh.GetNumberOfPoints(), worst


def main(argv):
    if len(argv) < 2:
        sys.stderr.write("usage: pvbatch %s /path/to/FaithfulPlugin.so\n" % argv[0])
        return 2
    from paraview.simple import Sphere, servermanager

    namespace = globals()
    load_plugin(argv, namespace, ("LipschitzChewMesher", "LipschitzChewImplicitMesher"))

    source = namespace["LipschitzChewImplicitMesher"](registrationName="ChewSphere")
    source.Surface = "Sphere"
    source.Surface.Radius = 1.0
    source.Bounds = [-1.3, 1.3, -1.3, 1.3, -1.3, 1.3]
    source.UpdatePipeline()
    points, worst = check_mesh(servermanager.Fetch(source), "implicit sphere")

    polyhedron = Sphere(registrationName="Polyhedron", Radius=1.0, ThetaResolution=48, PhiResolution=24)
    mesher = namespace["LipschitzChewMesher"](registrationName="ChewRemesh", Input=polyhedron)
    mesher.UpdatePipeline()
    points2, worst2 = check_mesh(servermanager.Fetch(mesher), "sphere mesh", tolerance=0.01)
    print("FaithfulPlugin: implicit sphere %d points (worst %.3g), remeshed sphere %d points (worst %.3g)"
          % (points, worst, points2, worst2))
    return 0


if __name__ == "__main__":
    run(main)
