// SPDX-License-Identifier: GPL-3.0-or-later
// What every benchmark needs to measure one method at a time: the method runs in a forked
// child, so that its peak resident memory (getrusage ru_maxrss) is its own, and its report
// (plain data with a char Error[] member) comes back through a pipe as bytes.
#pragma once

#include "Common/Geometry.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>

namespace faithful::testing
{
inline double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}

inline void CopyText(char* target, std::size_t size, const std::string& text)
{
  std::snprintf(target, size, "%s", text.c_str());
}

/// Runs `work` in a forked child and returns its report through a pipe.
template <class Report>
Report RunInChild(const std::function<Report()>& work)
{
  static_assert(std::is_trivially_copyable<Report>::value, "the report crosses a pipe as bytes");
  Report report;
  int channel[2];
  if (pipe(channel) != 0)
  {
    CopyText(report.Error, sizeof(report.Error), "pipe failed");
    return report;
  }
  std::fflush(stdout); // a child must not repeat buffered output
  const pid_t child = fork();
  if (child == 0)
  {
    close(channel[0]);
    Report result;
    try
    {
      result = work();
    }
    catch (const std::exception& e)
    {
      CopyText(result.Error, sizeof(result.Error), e.what());
    }
    catch (const faithful::InputError& e)
    {
      CopyText(result.Error, sizeof(result.Error), e.Message);
    }
    catch (...)
    {
      CopyText(result.Error, sizeof(result.Error), "unknown exception");
    }
    const char* bytes = reinterpret_cast<const char*>(&result);
    std::size_t written = 0;
    while (written < sizeof(result))
    {
      const ssize_t w = write(channel[1], bytes + written, sizeof(result) - written);
      if (w <= 0)
      {
        break;
      }
      written += static_cast<std::size_t>(w);
    }
    _exit(0);
  }
  close(channel[1]);
  if (child < 0)
  {
    close(channel[0]);
    CopyText(report.Error, sizeof(report.Error), "fork failed");
    return report;
  }
  char* bytes = reinterpret_cast<char*>(&report);
  std::size_t got = 0;
  while (got < sizeof(report))
  {
    const ssize_t r = read(channel[0], bytes + got, sizeof(report) - got);
    if (r <= 0)
    {
      break;
    }
    got += static_cast<std::size_t>(r);
  }
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (got != sizeof(report))
  {
    report = Report{};
    CopyText(report.Error, sizeof(report.Error),
      WIFSIGNALED(status) ? "child killed by signal " + std::to_string(WTERMSIG(status))
                          : std::string("child returned no report"));
  }
  return report;
}

/// The fastest successful report of each of two methods run `repeat` times each,
/// alternating, every run in a fresh child (Report::Ok, Report::Result.Seconds), and the
/// geometric mean over the rounds of first / second time within a round. On this machine
/// successive children of a fork run on alternating cores (0, 1, 0, 1, …: measured), and
/// the two cores differ in speed by up to 30%, for seconds at a time: so the order within
/// a round alternates too (first-second, second-first, …), each method gets each core
/// equally often, and over each two rounds the cores' difference cancels in the product.
template <class Report>
struct Alternated
{
  Report First, Second;
  double MeanRatio = 0.0; ///< geometric mean; 0 when no round had both runs succeed
};

template <class Report>
Alternated<Report> FastestOfAlternating(
  int repeat, const std::function<Report()>& first, const std::function<Report()>& second)
{
  Alternated<Report> best;
  double logSum = 0.0;
  int rounds = 0;
  auto keep = [](Report& kept, const Report& candidate, int run) {
    if (run == 0 || (candidate.Ok && (!kept.Ok || candidate.Result.Seconds < kept.Result.Seconds)))
    {
      kept = candidate;
    }
  };
  for (int run = 0; run < std::max(1, repeat); ++run)
  {
    Report a, b;
    if (run % 2 == 0)
    {
      a = RunInChild<Report>(first);
      b = RunInChild<Report>(second);
    }
    else
    {
      b = RunInChild<Report>(second);
      a = RunInChild<Report>(first);
    }
    keep(best.First, a, run);
    keep(best.Second, b, run);
    if (a.Ok && b.Ok && a.Result.Seconds > 0.0 && b.Result.Seconds > 0.0)
    {
      logSum += std::log(a.Result.Seconds / b.Result.Seconds);
      ++rounds;
    }
  }
  best.MeanRatio = rounds > 0 ? std::exp(logSum / rounds) : 0.0;
  return best;
}
} // namespace faithful::testing
