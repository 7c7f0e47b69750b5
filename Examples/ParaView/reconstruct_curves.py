# SPDX-License-Identifier: GPL-3.0-or-later
"""pvpython / pvbatch: load FaithfulPlugin, reconstruct curves from an "x y" sample file,
save the curves, and (with --picture, under xvfb-run -a) a screenshot.

    pvbatch Examples/ParaView/reconstruct_curves.py \\
        build-b/lib/paraview-5.11/plugins/FaithfulPlugin/FaithfulPlugin.so \\
        Testing/Data/three_curves_n4000_d0.005.xy out_dir [--picture]
"""
import os
import sys

from paraview.simple import (CSVReader, LoadPlugin, Render, SaveData, SaveScreenshot,
                             Show, TableToPoints, GetActiveViewOrCreate, ResetCamera)


def main(plugin, samples, out, picture):
    LoadPlugin(plugin, remote=False, ns=globals())
    os.makedirs(out, exist_ok=True)
    table = CSVReader(FileName=[samples], FieldDelimiterCharacters=" ", HaveHeaders=0,
                      AddTabFieldDelimiter=1, MergeConsecutiveDelimiters=1)
    points = TableToPoints(Input=table, XColumn="Field 0", YColumn="Field 1", a2DPoints=1)
    curves = NoisyCurveReconstruction(Input=points)  # noqa: F821 (defined by the plugin)
    curves.UpdatePipeline()
    SaveData(os.path.join(out, "curves_pv.vtp"), proxy=curves, ChooseArraysToWrite=0)
    if picture:
        view = GetActiveViewOrCreate("RenderView")
        Show(points, view)
        display = Show(curves, view)
        display.LineWidth = 3.0
        ResetCamera(view)
        Render(view)
        SaveScreenshot(os.path.join(out, "curves_pv.png"), view, ImageResolution=[900, 700])


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], "--picture" in sys.argv[4:])
