#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The cores' unit tests and the VTK filter tests built with AddressSanitizer and
# UndefinedBehaviorSanitizer (GCC) on stack A, and run: any report fails (leaks included).
# The Python, ParaView and benchmark parts are left out (an instrumented library under an
# uninstrumented interpreter needs the runtime preloaded).   bash Testing/sanitize.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../module/bootstrap.sh"
faithful_install a
build="$FAITHFUL_ROOT/build-asan"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$FAITHFUL_ROOT" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DFAITHFUL_WRAP_PYTHON=OFF -DFAITHFUL_BUILD_BENCHMARKS=OFF -DFAITHFUL_BUILD_PARAVIEW_PLUGIN=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target FaithfulCoreTests FaithfulFiltersCxxTests
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
# The three scaling tests of over 80 s instrumented (10^5-10^6 samples: the code paths of
# the smaller tests, at sizes) run in the uninstrumented legs only; the instrumented
# leg takes about 12 minutes of tests on two cores (measured 2026-12-21).
slow='VertexErrorDecreasesWithN|RefinedCylinderIsTheShortestNearby|ClosedExtractionSplitsChordsUpToTwoUnits'
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j "$(nproc)" -R '^(Core|Filters)\.' -E "$slow" \
  ${FAITHFUL_CTEST_ARGS:-}
