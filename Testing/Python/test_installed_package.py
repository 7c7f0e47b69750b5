# SPDX-License-Identifier: GPL-3.0-or-later
"""After `cmake --install` into a prefix, `faithful` imports with PYTHONPATH alone
(the RPATH finds the module's libraries: no LD_LIBRARY_PATH), and find_package(Faithful)
files are in place."""
import os
import subprocess
import sys
import tempfile

cmake, build = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as prefix:
    subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    package = os.path.join(prefix, "lib", "python3", "dist-packages")
    env["PYTHONPATH"] = package
    code = ("import faithful, sys; f = faithful.vtkNoisyCurveReconstruction(); m = faithful.vtkLipschitzChewMesher(); "
            "assert faithful.__file__.startswith(%r), faithful.__file__; print('installed faithful OK')" % package)
    result = subprocess.run([sys.executable, "-c", code], env=env)
    config = os.path.join(prefix, "lib", "cmake", "faithful", "FaithfulConfig.cmake")
    if not os.path.exists(config):
        print("FAILED: %s is not installed" % config)
        sys.exit(1)
    sys.exit(result.returncode)
