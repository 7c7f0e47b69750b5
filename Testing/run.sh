#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs every test: installs what is missing, builds, ctest.  bash Testing/run.sh [a|b]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../module/bootstrap.sh"
faithful_build "${1:-}"
cd "$FAITHFUL_BUILD_DIR"
# Rendering tests need an X server (ParaView and Debian VTK are GLX only).
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j "$(nproc)" ${FAITHFUL_CTEST_ARGS:-}
