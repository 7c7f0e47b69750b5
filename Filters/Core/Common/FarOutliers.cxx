// SPDX-License-Identifier: GPL-3.0-or-later
#include "Common/FarOutliers.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace faithful
{
template <int D>
std::vector<std::uint32_t> FindFarOutliers(const PointList<D>& points, double ratio)
{
  const std::size_t n = points.size();
  std::vector<std::uint32_t> far;
  if (n < 8 || !(ratio > 0.0))
  {
    return far;
  }
  Vec<D> median;
  std::vector<double> values(n);
  for (int k = 0; k < D; ++k)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      values[i] = points[i][k];
    }
    std::nth_element(values.begin(), values.begin() + n / 2, values.end());
    median[k] = values[n / 2];
  }
  // L-infinity: no square of a coordinate at 1e200 overflows.
  std::vector<std::pair<double, std::uint32_t>> radius(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    radius[i] = { (points[i] - median).cwiseAbs().maxCoeff(), static_cast<std::uint32_t>(i) };
  }
  // Only the upper half is scanned: sorted after the median is put in place.
  std::nth_element(radius.begin(), radius.begin() + n / 2, radius.end());
  std::sort(radius.begin() + n / 2, radius.end());
  const double medianRadius = radius[n / 2].first;
  if (!(medianRadius > 0.0) || !std::isfinite(medianRadius))
  {
    return far;
  }
  for (std::size_t j = n / 2 + 1; j < n; ++j)
  {
    if (radius[j].first > ratio * std::max(radius[j - 1].first, medianRadius))
    {
      for (std::size_t m = j; m < n; ++m)
      {
        far.push_back(radius[m].second);
      }
      std::sort(far.begin(), far.end());
      break;
    }
  }
  return far;
}

std::string FarOutlierWarning(std::size_t count, std::size_t total, double ratio)
{
  std::ostringstream message;
  message << count << " of the " << total << " samples lie more than " << ratio
          << " times farther from the others than the size of the rest and were left out as outliers";
  return message.str();
}

template <int D>
PointList<D> WithoutFarOutliers(
  const PointList<D>& points, const std::vector<std::uint32_t>& far, std::vector<std::uint32_t>& kept)
{
  PointList<D> result;
  kept.clear();
  result.reserve(points.size() - std::min(points.size(), far.size()));
  std::size_t next = 0;
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    if (next < far.size() && far[next] == i)
    {
      ++next;
      continue;
    }
    result.push_back(points[i]);
    kept.push_back(i);
  }
  return result;
}

template std::vector<std::uint32_t> FindFarOutliers<2>(const PointList<2>&, double);
template std::vector<std::uint32_t> FindFarOutliers<3>(const PointList<3>&, double);
template PointList<2> WithoutFarOutliers<2>(
  const PointList<2>&, const std::vector<std::uint32_t>&, std::vector<std::uint32_t>&);
template PointList<3> WithoutFarOutliers<3>(
  const PointList<3>&, const std::vector<std::uint32_t>&, std::vector<std::uint32_t>&);
} // namespace faithful
