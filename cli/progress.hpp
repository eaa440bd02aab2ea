#pragma once
// The progress bar of the commands a person waits for (simulate, system).
#include "golden/common/records/units.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

namespace wf::cli {

/// Characters of the progress bar.
inline constexpr int kProgressBarWidth = 40;

/// A progress callback (fraction done, 0..1) drawing "WHAT [###   ]  42%" on stderr: redrawn in place on
/// a TTY (`tty`), one "WHAT:  40%" line per 10 % otherwise.
inline std::function<void(double)> make_progress(const std::string& what, bool tty) {
  auto last = std::make_shared<int>(-1);
  return [what, tty, last](double f) {
    const int percent = static_cast<int>(std::floor(f * golden::units::kPercent));
    if (tty) {
      if (percent == *last) return;
      const int filled = static_cast<int>(f * kProgressBarWidth);
      fmt::print(stderr, "\r{} [{:<{}}] {:3d}%", what, std::string(static_cast<std::size_t>(filled), '#'),
                 kProgressBarWidth, percent);
      if (f >= 1.0) fmt::print(stderr, "\n");
    } else {
      if (percent / 10 == *last / 10) return;
      fmt::print(stderr, "{}: {:3d}%\n", what, percent / 10 * 10);
    }
    *last = percent;
  };
}

}  // namespace wf::cli
