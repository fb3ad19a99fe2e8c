// Stage: symplectic (semi-implicit) Euler, v += a dt then x += v dt (with the
// position's rounding carried into the next step, add_carried), and the
// divergence check: a non-finite value, a speed beyond solver.max_speed or a
// density runaway stops the run within the step it happens. The halves are
// apart so that the dfsph density solve can correct the velocities between them.
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {
namespace {

// Density beyond this many times the rest density is no weakly compressible
// flow any more: particles have piled up, and the next steps would explode.
constexpr float kMaxCompression = 50.0f;

// x += dx in float, keeping what the sum rounded away in `carry` and adding
// it back the next time (Knuth's two-sum, exact in round-to-nearest). A fine
// aerosol settles 1e-7 m a step: at a height of a few metres that is below
// half a float's spacing, and plain x += dx would never move it.
inline void add_carried(float& x, float& carry, float dx) {
  const float d = dx + carry;
  const float sum = x + d;
  const float d_taken = sum - x;
  const float x_taken = sum - d_taken;
  carry = (x - x_taken) + (d - d_taken);
  x = sum;
}

}  // namespace

void integrate_velocity(WorldState& w, double dt_d) {
  ParticleView P(w);
  const auto dt = static_cast<float>(dt_d);
#pragma omp parallel for schedule(static)
  for (uint32_t i = 0; i < P.n; ++i) {
    P.vx[i] += P.ax[i] * dt;
    P.vy[i] += P.ay[i] * dt;
    P.vz[i] += P.az[i] * dt;
  }
}

Status integrate_position(WorldState& w, double dt_d) {
  ParticleView P(w);
  const auto dt = static_cast<float>(dt_d);
  const float vmax2 = w.scene.solver.max_speed * w.scene.solver.max_speed;
  // Particles stand for their aerosol, which slips through the gas at its
  // settling speed along gravity (wisp/settling.h).
  const Vec3 g = w.scene.ambient.gravity;
  const float gl = length(g);
  const Vec3 down = gl > 0 ? g * (1.0f / gl) : Vec3{0, 0, 0};
  const std::vector<Mixture::Start>& start = w.mixture.start;
  const float delta0 = w.rest_number_density;
  float* cx = w.particles.f32(w.carry_x).data();
  float* cy = w.particles.f32(w.carry_y).data();
  float* cz = w.particles.f32(w.carry_z).data();
  uint32_t bad = std::numeric_limits<uint32_t>::max();
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (uint32_t i = 0; i < P.n; ++i) {
    const float slip = P.settling[i];
    add_carried(P.x[i], cx[i], (P.vx[i] + slip * down.x) * dt);
    add_carried(P.y[i], cy[i], (P.vy[i] + slip * down.y) * dt);
    add_carried(P.z[i], cz[i], (P.vz[i] + slip * down.z) * dt);
    P.T[i] += P.dT[i] * dt;
    P.age[i] += dt;
    const float v2 = P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i] + P.vz[i] * P.vz[i];
    // !(v2 <= vmax2) also catches NaN.
    if (!(v2 <= vmax2) || !std::isfinite(P.x[i] + P.y[i] + P.z[i] + P.T[i]) ||
        !(P.rho[i] <= kMaxCompression * P.m[i] * delta0)) {
      bad = std::min(bad, i);
    }
  }
  if (w.mixture.fades) {
#pragma omp parallel for schedule(static)
    for (uint32_t i = 0; i < P.n; ++i) {
      const Mixture::Start& s = start[P.comp[i]];
      P.visibility[i] = visibility(P.age[i], P.lifetime[i], s.fade_in, s.fade_out);
    }
  }
  if (bad == std::numeric_limits<uint32_t>::max()) return std::nullopt;

  const uint32_t i = bad;
  const float speed = std::sqrt(P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i] + P.vz[i] * P.vz[i]);
  Error e;
  e.kind = Error::Kind::diverged;
  e.where = fmt::format("t = {:.6f} s", w.time + dt_d);
  const float compression = P.rho[i] / (P.m[i] * delta0);
  if (!(compression <= kMaxCompression)) {
    e.message = fmt::format(
        "the simulation diverged: particle {} at ({:.4g}, {:.4g}, {:.4g}) m is compressed to {:.3g} times its rest "
        "density (limit {:g}): particles are piling onto one place; an emitter may be making far more particles "
        "than its shape and velocity carry away at solver.particle_spacing (lower its rate), or the time step is "
        "too long for solver.stiffness (lower solver.time_step)",
        P.id[i], P.x[i], P.y[i], P.z[i], compression, kMaxCompression);
    return e;
  }
  e.message = fmt::format(
      "the simulation diverged: particle {} at ({:.4g}, {:.4g}, {:.4g}) m has speed {:.4g} m/s "
      "and temperature {:.4g} K (limit solver.max_speed = {:g} m/s, step dt = {:.3g} s); "
      "lower solver.time_step (max or cfl, or fixed) or solver.stiffness, or raise solver.max_speed "
      "if the smoke is meant to move that fast",
      P.id[i], P.x[i], P.y[i], P.z[i], speed, P.T[i], w.scene.solver.max_speed, dt_d);
  return e;
}

}  // namespace wisp
