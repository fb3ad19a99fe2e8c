#pragma once
// Raw pointers into the particle arrays and step scratch, taken once per stage
// so the hot loops see plain float arrays. The scratch arrays are sized to the
// particles by the grid stage; a view taken before it (emission) must not use them.

#include <cstdint>

#include "sim/world_state.h"

namespace wisp {

struct ParticleView {
  float *x, *y, *z, *vx, *vy, *vz, *rho, *p, *T, *age, *lifetime, *m, *molar_mass, *loading, *settling,
      *visibility;
  uint8_t* comp;
  uint32_t* id;
  float *ax, *ay, *az, *dT, *wx, *wy, *wz, *wmag, *inv_delta, *p_d2, *alpha, *bdelta;
  uint32_t n;

  explicit ParticleView(WorldState& w) {
    Particles& P = w.particles;
    const auto& c = P.core();
    n = static_cast<uint32_t>(P.size());
    x = P.f32(c.x).data(); y = P.f32(c.y).data(); z = P.f32(c.z).data();
    vx = P.f32(c.vx).data(); vy = P.f32(c.vy).data(); vz = P.f32(c.vz).data();
    rho = P.f32(c.density).data(); p = P.f32(c.pressure).data();
    T = P.f32(c.temperature).data(); age = P.f32(c.age).data();
    lifetime = P.f32(c.lifetime).data();
    comp = P.u8(c.composition).data(); id = P.u32(c.id).data();
    const Mixture& mx = w.mixture;
    m = P.f32(mx.mass).data(); molar_mass = P.f32(mx.molar_mass).data(); loading = P.f32(mx.loading).data();
    settling = P.f32(mx.settling).data(); visibility = P.f32(mx.visibility).data();
    StepScratch& s = w.scratch;
    ax = s.ax.data(); ay = s.ay.data(); az = s.az.data(); dT = s.dtemp.data();
    wx = s.wx.data(); wy = s.wy.data(); wz = s.wz.data(); wmag = s.wmag.data();
    inv_delta = s.inv_delta.data(); p_d2 = s.p_d2.data(); alpha = s.alpha.data(); bdelta = s.bdelta.data();
  }
};

}  // namespace wisp
