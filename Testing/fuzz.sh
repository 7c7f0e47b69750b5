#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets of the cores (Testing/Fuzz, clang-14 with AddressSanitizer
# and UndefinedBehaviorSanitizer), replays every committed regression input, then fuzzes
# each target for FAITHFUL_FUZZ_SECONDS (default 60) from its seed corpus. Any crash,
# sanitizer report, leak or timeout fails. A finding is saved as build-fuzz/crash-*:
# copy it to Testing/Fuzz/regressions/<target>/ once fixed.   bash Testing/fuzz.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages="cmake ninja-build ccache clang-14 libfuzzer-14-dev libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev"
# shellcheck disable=SC2086
if [ "$(dpkg-query -W -f='${Status}\n' $packages 2>/dev/null | grep -c 'install ok installed')" -ne "$(echo $packages | wc -w)" ]; then
  echo "fuzz: installing $packages (apt)"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $packages >/dev/null
fi
build="$root/build-fuzz"
cmake -S "$root/Testing/Fuzz" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$build" -j "$(nproc)"
seconds="${FAITHFUL_FUZZ_SECONDS:-60}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for target in FuzzCurveReconstruction FuzzSurfaceReconstruction FuzzChewMesher FuzzDelPSCMesher; do
  regressions="$root/Testing/Fuzz/regressions/$target"
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    echo "== $target: the regression inputs"
    "$build/$target" -runs=1 "$regressions"/*
  fi
  echo "== $target: $seconds s from the seed corpus"
  work="$(mktemp -d)"
  cp "$root/Testing/Fuzz/corpus/$target/"* "$work/"
  # A fixed seed: the same mutations every run (FAITHFUL_FUZZ_SEED varies them). A unit
  # over 300 s is a finding (the slowest seen: a DelPSC input, 25 s instrumented).
  "$build/$target" -seed="${FAITHFUL_FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=300 -rss_limit_mb=4096 -max_len=2048 \
    -print_final_stats=1 -artifact_prefix="$build/crash-$target-" "$work" 2>&1 | grep -v "^#[0-9]*\s*\(NEW\|REDUCE\|pulse\)" || {
    echo "fuzz: $target found a failure (saved under $build/crash-$target-*)"; exit 1; }
  rm -rf "$work"
done
echo "fuzz: every target ran $seconds s without a finding"
