# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad and extreme inputs and parameters through the four filters, as a demanding user tries
them: every run must end with an error and an empty output, or with a valid output (with or
without a warning); never an empty output without a word, never an output that reaches a
far outlier, never a hang (ctest's timeout). Prints a table: inputs per filter, outcomes,
time. `--list` prints every case and its outcome."""
import math
import sys
import time

import vtk  # noqa: F401 (the whole VTK: the sources below)
from faithful import (vtkCoconeNoisySurface, vtkDelPSCMesher, vtkLipschitzChewMesher,
                      vtkNoisyCurveReconstruction)
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import (VTK_STRING, vtkCommand, vtkDoubleArray, vtkIntArray,
                                      vtkPoints, vtkStringArray, vtkMath)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkSphere
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkCylinderSource, vtkSphereSource

NAN = float("nan")
INF = float("inf")


class Messages:
    def __init__(self, obj):
        self.errors, self.warnings = [], []
        for event, store in ((vtkCommand.ErrorEvent, self.errors), (vtkCommand.WarningEvent, self.warnings)):
            @calldata_type(VTK_STRING)
            def catch(_obj, _event, text, store=store):
                store.append(text)
            obj.AddObserver(event, catch)
            obj.GetExecutive().AddObserver(event, catch)


def polydata(points, polys=(), verts=False):
    data = vtkPolyData()
    p = vtkPoints()
    p.SetDataTypeToDouble()
    for x in points:
        p.InsertNextPoint(*x)
    data.SetPoints(p)
    if polys:
        cells = vtkCellArray()
        for c in polys:
            cells.InsertNextCell(len(c), c)
        data.SetPolys(cells)
    if verts:
        cells = vtkCellArray()
        for i in range(len(points)):
            cells.InsertNextCell(1, [i])
        data.SetVerts(cells)
    return data


def rng(seed):
    state = [seed]

    def uniform():
        state[0] = (1103515245 * state[0] + 12345) % (1 << 31)
        return state[0] / float(1 << 31)
    return uniform


def circle_samples(n=600, noise=0.01, seed=1):
    u = rng(seed)
    pts = []
    for i in range(n):
        t = 2 * math.pi * i / n
        r = 1.0 + noise * (2 * u() - 1) + 0.3 * math.cos(3 * t)
        pts.append((r * math.cos(t), r * math.sin(t), 0.0))
    return pts


def sphere_samples(n=3000, noise=0.005, seed=2):
    u = rng(seed)
    pts = []
    golden = math.pi * (3 - math.sqrt(5))
    for i in range(n):
        z = 1 - 2 * (i + 0.5) / n
        r = math.sqrt(1 - z * z)
        t = golden * i
        s = 1 + noise * (2 * u() - 1)
        pts.append((s * r * math.cos(t) * 1.5, s * r * math.sin(t), s * z * 0.8))
    return pts


def mesh_of(source):
    source.Update()
    out = vtkPolyData()
    out.DeepCopy(source.GetOutput())
    return out


def sphere_mesh():
    s = vtkSphereSource()
    s.SetThetaResolution(24)
    s.SetPhiResolution(16)
    return mesh_of(s)


def cube_mesh():
    return mesh_of(vtkCubeSource())


def cylinder_mesh():
    c = vtkCylinderSource()
    c.SetResolution(24)
    return mesh_of(c)


def with_points(mesh, extra):
    out = vtkPolyData()
    out.DeepCopy(mesh)
    for x in extra:
        out.GetPoints().InsertNextPoint(*x)
    return out


def transformed(points, scale=1.0, shift=0.0):
    return [tuple(scale * c + shift for c in p) for p in points]


def mesh_transformed(mesh, scale=1.0, shift=0.0):
    out = vtkPolyData()
    out.DeepCopy(mesh)
    p = vtkPoints()
    p.SetDataTypeToDouble()  # float coordinates shifted by 1e6 would lose the model
    for i in range(mesh.GetNumberOfPoints()):
        x = mesh.GetPoint(i)
        p.InsertNextPoint(*(scale * c + shift for c in x))
    out.SetPoints(p)
    return out


def bounds_of(points):
    return [min(p[k] for p in points) for k in range(3)], [max(p[k] for p in points) for k in range(3)]


class Case:
    def __init__(self, filter_class, what, setup, region=None, budget=60.0):
        self.filter_class, self.what, self.setup, self.region, self.budget = filter_class, what, setup, region, budget


def run(case):
    f = case.filter_class()
    messages = Messages(f)
    start = time.time()
    case.setup(f)
    f.Update()
    seconds = time.time() - start
    out = f.GetOutput()
    cells = out.GetNumberOfCells()
    problems = []
    if messages.errors and cells:
        outcome = "error, output kept"
    elif messages.errors:
        outcome = "error"
    elif cells and messages.warnings:
        outcome = "warning"
    elif cells:
        outcome = "valid"
    elif messages.warnings:
        outcome = "empty, warned"
    else:
        outcome = "EMPTY WITHOUT A WORD"
        problems.append(outcome)
    if cells and case.region is not None:
        low, high = case.region
        size = max(h - l for l, h in zip(low, high))
        b = out.GetBounds()
        for k in range(3):
            if b[2 * k] < low[k] - size or b[2 * k + 1] > high[k] + size:
                problems.append("the output reaches %s beyond the data (%s)" % (str(b), case.region))
                break
    if seconds > case.budget:
        problems.append("took %.1f s" % seconds)
    return outcome, seconds, problems, messages


def samples(points, **kw):
    """A case's setup: the points as the filter's input."""
    return lambda f: f.SetInputData(polydata(points, **kw))


def curve_cases():
    F = vtkNoisyCurveReconstruction
    base = circle_samples()
    region = bounds_of(base)
    cases = []
    add = lambda what, setup, region=region: cases.append(Case(F, what, setup, region))
    add("no input points", samples([]))
    add("one point", samples([(0, 0, 0)]))
    add("seven points", samples(base[:7]))
    add("all points equal", samples([(1, 2, 3)] * 100))
    add("collinear", samples([(i, 2 * i, 0) for i in range(100)]))
    add("not planar", samples([(p[0], p[1], 0.5 * p[0] * p[1]) for p in base]))
    add("a NaN point", samples(base + [(NAN, 0, 0)]))
    add("an infinite point", samples(base + [(INF, 0, 0)]))
    for count in (1, 3, 30):
        add("%d points at 1e30" % count, samples(base + [(1e30, 1e30 * (i % 2), 0) for i in range(count)]))
    add("a point at 1e300", samples(base + [(1e300, -1e300, 0)]))
    add("a point at 1e6 from a unit curve", samples(base + [(1e6, 0, 0)]))
    for s, t in ((1e-9, 0), (1e9, 0), (1, 1e6), (1, 1e9), (1e-3, 1e3)):
        add("scaled %g shifted %g" % (s, t), samples(transformed(base, s, t)),
            region=bounds_of(transformed(base, s, t)))
    add("vertex cells", samples(base, verts=True))
    square = rng(7)
    add("random points in a square", samples([(square(), square(), 0) for _ in range(500)]))
    add("two circles 1e4 apart", samples(base + transformed(base, 1.0, 1e4)), region=None)
    ranges = {"FeatureSize": (0.0, 1e299), "Omega": (0.01, 4.0), "Rho": (1.0, 1000.0),
              "CoarseGrowthFactor": (1.01, 4.0), "MaxCoarseRadius": (0.01, 100.0),
              "MaxTiltAngle": (0.0, 45.0), "PruningExponent": (0.05, 1.0),
              "FeatureSizeIterations": (1, 10), "PlanarityTolerance": (0.0, 1.0),
              "NumberOfThreads": (0, 1024)}
    parameter_cases(cases, F, ranges, lambda f: f.SetInputData(polydata(base)), region)
    return cases


def parameter_cases(cases, F, ranges, set_input, region, skip_extremes=()):
    integer = {"FeatureSizeIterations", "NumberOfThreads", "SubdivisionLevels", "MaxNumberOfPoints"}
    for name, (low, high) in ranges.items():
        for label, value in (("minimum", low), ("maximum", high), ("NaN", NAN), ("+Inf", INF), ("-Inf", -INF),
                             ("below range", low - 1 - abs(low)), ("above range", 2 * high + 1)):
            if name in integer and label in ("NaN", "+Inf", "-Inf"):
                continue
            if (name, label) in skip_extremes:
                continue
            value = int(value) if name in integer and label not in ("NaN", "+Inf", "-Inf") else value

            def setup(f, name=name, value=value):
                set_input(f)
                getattr(f, "Set" + name)(value)
            cases.append(Case(F, "%s %s (%g)" % (name, label, value), setup, region))
    def all_at(index):
        def setup(f):
            set_input(f)
            for name, r in ranges.items():
                if (name, "all") in skip_extremes:
                    continue
                getattr(f, "Set" + name)(r[index])
        return setup
    cases.append(Case(F, "every parameter at its minimum", all_at(0), region))
    cases.append(Case(F, "every parameter at its maximum", all_at(1), region))


def cocone_cases():
    F = vtkCoconeNoisySurface
    base = sphere_samples()
    region = bounds_of(base)
    cases = []
    add = lambda what, setup, region=region: cases.append(Case(F, what, setup, region))
    add("no input points", samples([]))
    add("three points", samples(base[:3]))
    add("all points equal", samples([(1, 2, 3)] * 200))
    add("coplanar", samples([(p[0], p[1], 0.0) for p in base]))
    add("collinear", samples([(i, 2 * i, 3 * i) for i in range(200)]))
    add("a NaN point", samples(base + [(NAN, 0, 0)]))
    add("an infinite point", samples(base + [(0, -INF, 0)]))
    for count in (1, 5, 60):
        add("%d points at 1e30" % count, samples(base + [(1e30 * (i % 3 - 1), 1e30, 2e30) for i in range(count)]))
    add("a point at 1e300", samples(base + [(1e300, 1e300, -1e300)]))
    add("a point at 1e5 from a unit sphere", samples(base + [(1e5, 0, 0)]))
    for s, t in ((1e-9, 0), (1e9, 0), (1, 1e6), (1, 1e9)):
        add("scaled %g shifted %g" % (s, t), samples(transformed(base, s, t)),
            region=bounds_of(transformed(base, s, t)))
    add("vertex cells", samples(base, verts=True))
    add("two spheres 1e4 apart", samples(base + transformed(base, 1.0, 1e4)), region=None)
    ranges = {"FeatureSize": (0.0, 1e299), "Omega": (0.01, 4.0), "Gamma": (0.01, 1.0),
              "Rho": (1.0, 1000.0), "CoarseGrowthFactor": (1.01, 4.0), "MaxCoarseRadius": (0.01, 100.0),
              "MaxTiltAngle": (0.0, 45.0), "PruningExponent": (0.05, 2.0), "PruningScale": (0.01, 10.0),
              "CoconeAngle": (1.0, 60.0), "MaxCoconeAngle": (0.0, 60.0), "SharpEdgeAngle": (180.0, 360.0),
              "TrimmingFraction": (0.0, 0.5), "SubdivisionLevels": (0, 3), "FeatureSizeIterations": (1, 10),
              "NumberOfThreads": (0, 1024)}
    parameter_cases(cases, F, ranges, lambda f: f.SetInputData(polydata(base)), region)
    return cases


def chew_cases():
    F = vtkLipschitzChewMesher
    cases = []
    sphere, cube = sphere_mesh(), cube_mesh()
    unit = ([-1, -1, -1], [1, 1, 1])
    add = lambda what, setup, region=unit: cases.append(Case(F, what, setup, region))
    add("nothing", lambda f: None)
    add("empty mesh", lambda f: f.SetInputData(vtkPolyData()))
    add("points only", lambda f: f.SetInputData(polydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)])))
    add("sphere", lambda f: f.SetInputData(sphere))
    add("cube (unwelded faces)", lambda f: f.SetInputData(cube))
    add("sphere + unused point at 1e30", lambda f: f.SetInputData(with_points(sphere, [(1e30, 0, 0)])))
    add("sphere + unused NaN point", lambda f: f.SetInputData(with_points(sphere, [(NAN, 0, 0)])))
    add("sphere + unused point at 1e300", lambda f: f.SetInputData(with_points(sphere, [(-1e300, 0, 1e300)])))
    add("a NaN vertex", lambda f: f.SetInputData(polydata([(0, 0, 0), (1, 0, 0), (NAN, 1, 0), (0, 0, 1)],
                                                          [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)])))
    add("a triangle with an id out of range", lambda f: f.SetInputData(polydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 7)])))
    add("one triangle", lambda f: f.SetInputData(polydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)])))
    add("degenerate triangles only", lambda f: f.SetInputData(polydata([(0, 0, 0), (1, 0, 0), (2, 0, 0)], [(0, 1, 2), (0, 0, 1)])))
    for s, t in ((1e-9, 0), (1e9, 0), (1, 1e6)):
        add("sphere scaled %g shifted %g" % (s, t), lambda f, s=s, t=t: f.SetInputData(mesh_transformed(sphere, s, t)),
            region=([s * -1 + t] * 3, [s * 1 + t] * 3))
    for eps in (1e-300, 1e-6, 0.5, 1.0, 17.0, 1e6, 1e299):
        add("epsilon %g on the sphere" % eps, lambda f, e=eps: (f.SetInputData(sphere), f.SetEpsilon(e)))

    def implicit(bounds, eps=0.0):
        def setup(f):
            s = vtkSphere()
            s.SetRadius(0.8)
            f.SetImplicitFunction(s)
            f.SetBounds(*bounds)
            f.SetEpsilon(eps)
        return setup
    add("implicit sphere", implicit((-1, 1, -1, 1, -1, 1)))
    add("implicit, bounds +-1e30", implicit((-1e30, 1e30) * 3))
    add("implicit, NaN bounds", implicit((NAN, 1, -1, 1, -1, 1)))
    add("implicit, empty bounds", implicit((1, -1, -1, 1, -1, 1)))
    add("implicit, bounds miss the surface", implicit((2, 3, 2, 3, 2, 3)))
    add("implicit, epsilon = diagonal / 4", implicit((-1, 1, -1, 1, -1, 1), 2 * math.sqrt(3) / 4))
    add("implicit, epsilon = 10 x diagonal", implicit((-1, 1, -1, 1, -1, 1), 20 * math.sqrt(3)))
    ranges = {"Epsilon": (0.0, 1e299), "MaxRadiusEdgeRatio": (1.0, 100.0), "MaxNumberOfPoints": (4, 2 ** 62),
              "RelativeSampleSpacing": (1e-4, 0.25)}
    parameter_cases(cases, F, ranges, lambda f: f.SetInputData(sphere), unit,
                    skip_extremes={("MaxNumberOfPoints", "above range"), ("MaxNumberOfPoints", "below range")})
    return cases


def delpsc_cases():
    F = vtkDelPSCMesher
    cases = []
    cube, cylinder = cube_mesh(), cylinder_mesh()
    unit = ([-1, -1, -1], [1, 1, 1])
    add = lambda what, setup, region=unit: cases.append(Case(F, what, setup, region, budget=120.0))

    def patch(array):
        def setup(f):
            data = vtkPolyData()
            data.DeepCopy(cylinder)
            data.GetCellData().AddArray(array)
            f.SetInputData(data)
            f.SetPatchIdArrayName(array.GetName())
        return setup

    def ints(name, count, components=1):
        a = vtkIntArray()
        a.SetName(name)
        a.SetNumberOfComponents(components)
        a.SetNumberOfTuples(count)
        for i in range(count * components):
            a.SetValue(i, i % 3)
        return a
    add("nothing", lambda f: None)
    add("empty mesh", lambda f: f.SetInputData(vtkPolyData()))
    add("cube (unwelded faces)", lambda f: f.SetInputData(cube))
    add("cylinder", lambda f: f.SetInputData(cylinder))
    add("cylinder + unused point at 1e30", lambda f: f.SetInputData(with_points(cylinder, [(1e30, 0, 0)])))
    add("cylinder + unused NaN point", lambda f: f.SetInputData(with_points(cylinder, [(0, NAN, 0)])))
    add("a triangle with an id out of range", lambda f: f.SetInputData(polydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 9)])))
    add("degenerate triangles only", lambda f: f.SetInputData(polydata([(0, 0, 0), (1, 0, 0), (2, 0, 0)], [(0, 1, 2), (1, 1, 2)])))
    add("PatchId missing", lambda f: (f.SetInputData(cylinder), f.SetPatchIdArrayName("Nope")))
    add("PatchId shorter than the cells", patch(ints("PatchId", 5)))
    add("PatchId of 3 components", patch(ints("PatchId", cylinder.GetNumberOfCells(), 3)))
    doubles = vtkDoubleArray()
    doubles.SetName("PatchId")
    doubles.SetNumberOfTuples(cylinder.GetNumberOfCells())
    for i in range(cylinder.GetNumberOfCells()):
        doubles.SetValue(i, NAN if i == 0 else i % 2)
    add("PatchId with a NaN", patch(doubles))
    strings = vtkStringArray()
    strings.SetName("PatchId")
    strings.SetNumberOfTuples(cylinder.GetNumberOfCells())
    add("PatchId of strings", patch(strings))
    for s, t in ((1e-9, 0), (1e9, 0), (1, 1e6)):
        add("cylinder scaled %g shifted %g" % (s, t), lambda f, s=s, t=t: f.SetInputData(mesh_transformed(cylinder, s, t)),
            region=([s * -1 + t] * 3, [s * 1 + t] * 3))
    ranges = {"FeatureAngle": (0.0, 180.0), "Lambda": (0.0, 1e299), "MaxNumberOfPoints": (16, 2 ** 62)}
    parameter_cases(cases, F, ranges, lambda f: f.SetInputData(cylinder), unit,
                    skip_extremes={("MaxNumberOfPoints", "above range"), ("MaxNumberOfPoints", "below range")})
    return cases


def main():
    verbose = "--list" in sys.argv
    failures = []
    rows = []
    for name, make in (("vtkNoisyCurveReconstruction", curve_cases), ("vtkCoconeNoisySurface", cocone_cases),
                       ("vtkLipschitzChewMesher", chew_cases), ("vtkDelPSCMesher", delpsc_cases)):
        counts, total, slowest = {}, 0.0, (0.0, "")
        cases = make()
        for case in cases:
            outcome, seconds, problems, messages = run(case)
            counts[outcome] = counts.get(outcome, 0) + 1
            total += seconds
            slowest = max(slowest, (seconds, case.what))
            if verbose:
                text = (messages.errors or messages.warnings or [""])[0]
                text = text.split("): ", 1)[-1].replace("\n", " ")[:150]
                print("%-28s %-48s %-20s %6.2f s  %s" % (name, case.what, outcome, seconds, text.strip()))
            for p in problems:
                failures.append("%s, %s: %s (errors %s, warnings %s)" % (name, case.what, p, messages.errors, messages.warnings))
        rows.append((name, len(cases), counts, total, slowest))
    print("| filter | inputs | outcomes | total time | slowest |")
    print("|---|---|---|---|---|")
    for name, n, counts, total, slowest in rows:
        print("| %s | %d | %s | %.1f s | %.2f s (%s) |" % (name, n, ", ".join("%s %d" % kv for kv in sorted(counts.items())),
                                                           total, slowest[0], slowest[1]))
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
