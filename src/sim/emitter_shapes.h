#pragma once
// Where emitters put particles: random points in a shape (continuous mode) and
// a cubic lattice at the particle spacing filling it (burst mode).

#include <cstddef>
#include <vector>

#include "core/rng.h"
#include "wisp/scene.h"
#include "wisp/vec3.h"

namespace wisp {

// A uniformly distributed point in the shape (a point is itself; a disc is
// filled in its plane).
Vec3 sample_shape(const ShapeDef& s, Pcg32& rng);
// A uniformly distributed point in the ball of the given radius around 0.
Vec3 sample_ball(float radius, Pcg32& rng);
// The lattice points at `spacing` that fill the shape, centred on it. A disc
// gets one layer in its plane; a point, one particle.
void lattice_points(const ShapeDef& s, float spacing, std::vector<Vec3>& out);
// How many points lattice_points() gives, counted without building them (so a
// scene can be checked before anything is allocated); +inf beyond 2^53.
double lattice_count(const ShapeDef& s, float spacing);
// Half the size of the axis-aligned box round an emitter shape (a disc or a
// sphere: its radius along every axis, as a disc's plane may lie any way).
Vec3 shape_half_extent(const ShapeDef& s);
// Two unit vectors that with n form an orthonormal basis.
void orthonormal_basis(Vec3 n, Vec3& t1, Vec3& t2);

}  // namespace wisp
