#pragma once
// Time spent in each stage of the step, accumulated over steps. The stages are
// those of World::step(), in order.

#include <array>
#include <chrono>
#include <cstdint>
#include <string_view>

namespace wisp {

// pressure: the dfsph solves (zero with wcsph, whose pressure is a force).
enum class Stage : uint8_t { emit, grid, density, pressure, forces, integrate, collide, retire, count };

constexpr std::array<std::string_view, static_cast<int>(Stage::count)> stage_names = {
    "emit", "grid", "density", "pressure", "forces", "integrate", "collide", "retire"};

struct Profile {
  std::array<double, static_cast<int>(Stage::count)> seconds{};  // per stage
  uint64_t steps = 0;

  double total() const {
    double t = 0;
    for (double s : seconds) t += s;
    return t;
  }
  double& operator[](Stage s) { return seconds[static_cast<int>(s)]; }
  double operator[](Stage s) const { return seconds[static_cast<int>(s)]; }
};

// Adds the lifetime of the scope to one stage of a profile.
class StageTimer {
 public:
  StageTimer(Profile& p, Stage s) : p_(p), s_(s), t0_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    p_[s_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  Profile& p_;
  Stage s_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace wisp
