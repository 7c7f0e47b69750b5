// SPDX-License-Identifier: GPL-3.0-or-later
// Small geometric vocabulary shared by every core: fixed-size Eigen vectors and the
// callback through which a core reports progress and learns that it must stop.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

namespace faithful
{
template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

template <int D>
using PointList = std::vector<Vec<D>>;

/// Called with a fraction in [0, 1]; returning false asks the core to stop early.
/// Always called from the thread that started the core.
using ProgressCallback = std::function<bool(double)>;

/// Thrown by a core when its caller aborted through the ProgressCallback.
struct Aborted
{
};

/// Thrown by a core on input it cannot process; the message is meant for the user.
struct InputError
{
  std::string Message;
};
} // namespace faithful
