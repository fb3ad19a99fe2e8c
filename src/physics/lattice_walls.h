#pragma once
// The domain's walls in air mode. There the air fills a cubic lattice whose
// first points lie half a spacing inside each wall (sim/air.cpp; a max wall,
// where the extent is not whole spacings, is taken half a spacing past the
// lattice's last point: sim/boundary.cpp), so what a wall stands in for is
// that lattice continued behind it, and the neighbours it adds can be summed
// point by point instead of integrated over planes
// (physics/boundary_density.h, which colliders at any angle keep).
// For a particle of the lattice at rest the walls then add exactly what the
// missing points would: its number density is the lattice's own, the solver
// sees no error and moves nothing (the plane integrals are off by +0.07% at a
// wall and -0.2% at a corner, enough to stir a closed box at 1 cm/s).
//
// Where walls on different axes meet, the regions beyond them overlap, and
// the sum is taken by inclusion and exclusion over the regions beyond one,
// two and three walls: T = sum T1 - sum T2 + T3, each a table of the lattice
// sum over the points beyond those walls, as a function of the particle's
// distances to them. Regions beyond opposite walls of one axis never
// overlap. The tables' samples fall on the lattice's distances (half a
// spacing plus whole spacings), where interpolation is exact; between them a
// Catmull-Rom spline, whose derivative is the gradient, so that the push the
// solver applies is the exact slope of the density it measures (with the
// sums' own derivative interpolated instead, the two differed by 4-8 % between
// samples, and still air stirred itself from the difference).

#include <array>
#include <vector>

#include "core/kernel.h"

namespace wisp {

class LatticeWalls {
 public:
  // A wall near a particle: its axis (0..2), the particle's distance from it
  // and the sign of d(distance)/dx along the axis (+1 for a min wall).
  struct Wall {
    int axis;
    float distance;
    float sign;
  };
  // What the walls add to the number density (1/m^3), and its gradient.
  struct Share {
    float density = 0;
    std::array<float, 3> gradient{};
  };

  LatticeWalls() = default;
  LatticeWalls(const CubicSpline& k, float spacing);

  bool built() const { return n_ > 0; }
  // Beyond this distance a wall adds nothing.
  float reach() const { return hi_; }
  // At most two walls per axis, in any order.
  Share share(const Wall* walls, int count) const;
  // What the walls at lo[a] and hi[a] along each axis add at x (a wall
  // that is not there at -infinity or +infinity).
  Share share_at(const float lo[3], const float hi[3], const float x[3]) const;

 private:
  float base_ = 0, hi_ = 0, inv_step_ = 0;
  int n_ = 0;                // samples per axis, from base_ one step apart
  std::vector<float> v1_;    // the sums beyond one wall: n
  std::vector<float> v2_;    // beyond two: n^2, [a][b]
  std::vector<float> v3_;    // beyond three: n^3, [a][b][c]
};

}  // namespace wisp
