# SPDX-License-Identifier: GPL-3.0-or-later
"""Image regression of a Python example (run under xvfb-run -a).

    test_example_image.py EXAMPLE.py PICTURE.png BASELINE.png

The example writes PICTURE.png, compared with Testing/Baseline/BASELINE.png by vtkImageDifference.
FAITHFUL_REGENERATE_BASELINES=1 rewrites the baseline and fails on purpose; a missing
baseline fails too.
"""
import os
import shutil
import subprocess
import sys

import vtkmodules.vtkImagingCore  # noqa: F401
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

# Allowed thresholded error: anti-aliasing and line rasterisation differ slightly between
# Mesa builds and VTK 9.1 / 9.2; a wrong curve changes thousands of pixels.
THRESHOLD = 20.0


def main():
    script, picture_name, baseline_name = sys.argv[1:4]
    out = os.path.join(os.environ["FAITHFUL_TEST_OUTPUT_DIR"], "example_image_" + os.path.splitext(script)[0])
    os.makedirs(out, exist_ok=True)
    example = os.path.join(os.environ["FAITHFUL_EXAMPLES_DIR"], "Python", script)
    subprocess.run([sys.executable, example, "--output", out], check=True)
    picture = os.path.join(out, picture_name)
    baseline = os.path.join(os.environ["FAITHFUL_BASELINE_DIR"], baseline_name)
    if os.environ.get("FAITHFUL_REGENERATE_BASELINES") == "1":
        shutil.copyfile(picture, baseline)
        print("Baseline %s regenerated: review it, commit it, rerun. This run fails on purpose." % baseline)
        return 1
    if not os.path.exists(baseline):
        print("FAILED: baseline %s is missing (FAITHFUL_REGENERATE_BASELINES=1 writes it)" % baseline)
        return 1
    readers = []
    for path in (picture, baseline):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    diff = vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.Update()
    error = diff.GetThresholdedError()
    print("thresholded image error: %g (allowed %g)" % (error, THRESHOLD))
    if error > THRESHOLD:
        print("FAILED: %s differs from %s" % (picture, baseline))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
