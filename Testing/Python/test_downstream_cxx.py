# SPDX-License-Identifier: GPL-3.0-or-later
"""Install Faithful into a prefix, build Examples/Cxx against it with find_package(Faithful),
run it on shipped data: the CMake package works for a downstream project."""
import os
import subprocess
import sys
import tempfile

cmake, build, source = sys.argv[1], sys.argv[2], sys.argv[3]
with tempfile.TemporaryDirectory() as work:
    prefix = os.path.join(work, "prefix")
    subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)
    example_build = os.path.join(work, "build")
    subprocess.run([cmake, "-S", os.path.join(source, "Examples", "Cxx"), "-B", example_build, "-G", "Ninja",
                    "-DCMAKE_PREFIX_PATH=" + prefix] + sys.argv[4:], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([cmake, "--build", example_build], check=True, stdout=subprocess.DEVNULL)
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    data = os.path.join(os.environ["FAITHFUL_TEST_DATA_DIR"], "three_curves_n4000_d0.005.xy")
    result = subprocess.run([os.path.join(example_build, "ReconstructCurves"), data,
                             os.path.join(work, "curves.vtp")], env=env, capture_output=True, text=True)
    print(result.stdout, result.stderr)
    if result.returncode != 0 or not result.stdout.startswith("3 curves"):
        print("FAILED: the downstream example did not reconstruct 3 curves")
        sys.exit(1)
