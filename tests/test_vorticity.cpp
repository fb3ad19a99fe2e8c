// Vorticity and its confinement against the flow they describe: the SPH curl
// of a rigid rotation, and confinement feeding (not draining) a shear layer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "support.h"
#include "validation/experiments.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using test::scene_from;

// A rigid rotation v = Omega x x has curl 2 Omega everywhere: the SPH curl
// must give that in the interior, within 2% (the kernel's discretisation
// error on a lattice). Before the sign was mended it gave -2.02 Omega.
TEST(Vorticity, RigidRotationGivesTwiceTheAngularVelocity) {
  const auto r = validation::rigid_rotation(1.0);
  std::printf("rigid rotation at 1 rad/s: omega_z within %.3g%% of 2 rad/s, cross terms %.2g, on %d interior "
              "particles\n", 100 * r.largest_error, r.largest_cross, r.interior);
  ASSERT_GT(r.interior, 100);
  EXPECT_LT(r.largest_error, 0.02);
  EXPECT_LT(r.largest_cross, 0.02);
}

double kinetic_energy(const World& w) {
  const Particles& P = w.particles();
  const auto& c = P.core();
  const auto m = P.f32(P.find("mass"));
  double e = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double vx = P.f32(c.vx)[i], vy = P.f32(c.vy)[i], vz = P.f32(c.vz)[i];
    e += 0.5 * m[i] * (vx * vx + vy * vy + vz * vz);
  }
  return e;
}

// Two slabs sliding past each other at +-0.2 m/s in zero gravity: viscosity
// and the free edges take energy out; confinement (Fedkiw, Stam & Jensen
// 2001) puts rotational energy back where vorticity concentrates, so with it
// the layer keeps at least the energy it keeps without.
double shear_layer_energy(float confinement) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "shear layer",
    "domain": {"min": [-1, -1, -1], "max": [1, 1, 1]},
    "ambient": {"gravity": [0, 0, 0]},
    "solver": {"particle_spacing": 0.02, "drag": 0, "turbulence": {"amplitude": 0}, "cooling_rate": 0},
    "emitters": [
      {"mode": "burst", "shape": {"type": "box", "center": [0, 0.05, 0], "size": [0.4, 0.1, 0.2]},
       "velocity": [0.2, 0, 0], "lifetime": 100},
      {"mode": "burst", "shape": {"type": "box", "center": [0, -0.05, 0], "size": [0.4, 0.1, 0.2]},
       "velocity": [-0.2, 0, 0], "lifetime": 100}
    ]
  })");
  j["solver"]["vorticity_confinement"] = confinement;
  World w(test::compiled(scene_from(j.dump())));
  if (auto e = w.advance_to(0.5)) ADD_FAILURE() << e->text();
  return kinetic_energy(w);
}

TEST(Vorticity, ConfinementDoesNotDrainAShearLayer) {
  const double free = shear_layer_energy(0), confined2 = shear_layer_energy(2), confined5 = shear_layer_energy(5);
  std::printf("shear layer kinetic energy at 0.5 s: %.4g J unconfined, %.4g J at 2, %.4g J at 5\n", free, confined2,
              confined5);
  EXPECT_GE(confined2, free);
  EXPECT_GE(confined5, confined2);
}

}  // namespace
}  // namespace wisp
