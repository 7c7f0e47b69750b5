// SPDX-License-Identifier: GPL-3.0-or-later
// A parallel loop over independent items that reports progress and honours abort from
// the calling thread only (VTK's progress events must not fire from worker threads).
#pragma once

#include "Common/Geometry.h"

#include <cstddef>
#include <functional>

namespace faithful
{
/// Runs body(i) for i in [0, n) on up to `threads` threads (0 = hardware concurrency).
/// progress(fraction) is called from the calling thread; when it returns false the
/// remaining items are skipped and Aborted is thrown once all threads have stopped.
/// The first exception thrown by a body is rethrown on the calling thread.
void ParallelFor(std::size_t n, const std::function<void(std::size_t)>& body,
  const ProgressCallback& progress, double progressBegin, double progressEnd,
  unsigned threads = 0);
} // namespace faithful
