#include "progress.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

namespace wisp::cli {
namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(seconds);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

void ProgressReporter::update(const RunProgress& p) {
  if (quiet_) return;
  const double frac = p.frames > 0 ? static_cast<double>(p.frame) / p.frames : 1.0;
  const double rate = p.wall_seconds > 0 ? static_cast<double>(p.steps) / p.wall_seconds : 0.0;
  const double left = frac > 0 ? p.wall_seconds * (1.0 - frac) / frac : 0.0;
  if (terminal_) {
    const int width = 24;
    const int full = static_cast<int>(frac * width);
    const std::string bar = std::string(full, '#') + std::string(width - full, '.');
    std::fprintf(stderr, "\r[%s] frame %d/%d  t %.2f/%.2f s  %zu particles  %.0f steps/s  %s left ",
                 bar.c_str(), p.frame, p.frames, p.time, p.end_time, p.particles, rate, clock_text(left).c_str());
    std::fflush(stderr);
    drawn_ = true;
    return;
  }
  if (p.frame < next_line_frame_ && p.frame != p.frames) return;
  next_line_frame_ = p.frame + std::max(1, p.frames / 10);
  std::fprintf(stderr, "wisp: frame %d/%d  t = %.3f s  %zu particles  %.0f steps/s  %s left\n", p.frame, p.frames,
               p.time, p.particles, rate, clock_text(left).c_str());
}

void ProgressReporter::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace wisp::cli
