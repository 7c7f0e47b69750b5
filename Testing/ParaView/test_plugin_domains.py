# SPDX-License-Identifier: GPL-3.0-or-later
"""FaithfulPlugin in pvbatch: every numeric property's range domain in the XML equals the
filter's own clamp range (Get<Name>MinValue / Get<Name>MaxValue of the class the proxy
makes, from the `faithful` package; an XML domain without a maximum stands for the
filter's unbounded one), and the filter refuses NaN for it (an error, the value unchanged).

    PYTHONPATH=<build>/lib/python3/dist-packages pvbatch test_plugin_domains.py /path/to/FaithfulPlugin.so
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from plugin_test import check, load_plugin, run  # noqa: E402

PROXIES = ("NoisyCurveReconstruction", "CoconeNoisySurface", "DelPSCMesher", "LipschitzChewMesher",
           "LipschitzChewImplicitMesher")


def main(argv):
    from paraview.simple import Sphere
    from vtkmodules.vtkCommonCore import vtkObject

    namespace = globals()
    load_plugin(argv, namespace, PROXIES)
    compared = 0
    import faithful  # the same classes, wrapped for Python (the proxy's object is not)
    for name in PROXIES:
        proxy = namespace[name](Input=Sphere()) if name not in ("LipschitzChewImplicitMesher",) else namespace[name]()
        vtk_object = getattr(faithful, proxy.GetClientSideObject().GetClassName())()
        iterator = proxy.SMProxy.NewPropertyIterator()
        iterator.Begin()
        while not iterator.IsAtEnd():
            key, prop = iterator.GetKey(), iterator.GetProperty()
            iterator.Next()
            domain = prop.GetDomain("range")
            getter = getattr(vtk_object, "Get%sMinValue" % key, None)
            if domain is None or getter is None or not prop.IsA("vtkSMVectorProperty"):
                continue
            low, high = getter(), getattr(vtk_object, "Get%sMaxValue" % key)()
            check(domain.GetMinimumExists(0) and domain.GetMinimum(0) == low,
                  "%s.%s: the XML minimum %s is not the filter's %s"
                  % (name, key, domain.GetMinimum(0) if domain.GetMinimumExists(0) else "(none)", low))
            if domain.GetMaximumExists(0):
                check(domain.GetMaximum(0) == high, "%s.%s: the XML maximum %s is not the filter's %s"
                      % (name, key, domain.GetMaximum(0), high))
            else:
                check(high >= 1e18, "%s.%s: the XML has no maximum, the filter clamps at %s" % (name, key, high))
            if prop.IsA("vtkSMDoubleVectorProperty"):
                before = getattr(vtk_object, "Get%s" % key)()
                vtkObject.GlobalWarningDisplayOff()
                getattr(vtk_object, "Set%s" % key)(float("nan"))
                vtkObject.GlobalWarningDisplayOn()
                after = getattr(vtk_object, "Get%s" % key)()
                check(after == before and not math.isnan(after), "%s.%s: NaN was accepted" % (name, key))
            compared += 1
    check(compared >= 30, "only %d ranges compared" % compared)
    print("%d property ranges equal the filters' clamp ranges" % compared)
    return 0


if __name__ == "__main__":
    run(main)
