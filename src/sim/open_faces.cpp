#include "sim/open_faces.h"

#include <omp.h>

#include <cmath>
#include <cstring>

#include "sim/air.h"
#include "sim/air_band.h"
#include "sim/neighbour_gather.h"
#include "sim/stages.h"
#include "sim/view.h"

namespace wisp {

int buffer_face(const DomainDef& d, Vec3 x) {
  int outflow = -1;
  for (int a = 0; a < 3; ++a) {
    const int f = x[a] < d.min[a] ? 2 * a : x[a] > d.max[a] ? 2 * a + 1 : -1;
    if (f < 0) continue;
    if (d.is_wall(f)) return -1;
    if (d.face_type(f) == FaceType::inflow) return f;
    if (outflow < 0) outflow = f;
  }
  return outflow;
}

bool past_buffers(const DomainDef& d, float depth, Vec3 x) {
  for (int f = 0; f < kFaceCount; ++f) {
    const int a = face_axis(f);
    const float reach = d.is_wall(f) ? 0.0f : depth;
    if (face_is_max(f) ? x[a] > d.max[a] + reach : x[a] < d.min[a] - reach) return true;
  }
  return false;
}

void update_buffers(WorldState& w, bool with_ghosts) {
  OpenFaces& open = w.open;
  if (!open.active) return;
  ParticleView P(w);
  const DomainDef& d = w.scene.domain;
  open.index.clear();
  std::vector<int8_t>& face = w.scratch.buffer_face;
  face.assign(P.n, -1);
  for (uint32_t i = 0; i < P.n; ++i) {
    const Vec3 x{P.x[i], P.y[i], P.z[i]};
    face[i] = static_cast<int8_t>(buffer_face(d, x));
    // The band's still air only: smoke that entered this step belongs to the band.
    if (face[i] < 0 && P.comp[i] == w.air && in_band_buffer(w, x)) face[i] = kBandBuffer;
    if (face[i] >= 0) open.index.push_back(i);
  }
  open.velocity.resize(open.index.size());
  const CubicSpline K = w.kernel;
  // An outflow's particle takes the kernel-weighted mean velocity of the
  // fluid next to it (none: it keeps its own), and so does the band's; an
  // inflow's, the face's. A ghost's its owner finds, whose neighbours it
  // sees whole.
  const uint32_t own_lo = w.own_begin, own_hi = w.own_end;
#pragma omp parallel
  {
    std::vector<uint32_t>& nbr = w.scratch.neighbours[static_cast<std::size_t>(omp_get_thread_num())];
    NeighbourQuery query(w.grid, w.grid_scratch, P.x, P.y, P.z, K.support2);
#pragma omp for schedule(static)
    for (std::size_t b = 0; b < open.index.size(); ++b) {
      const uint32_t i = open.index[b];
      const int f = static_cast<uint8_t>(face[i]);  // i is in a buffer: a face's (0..5) or the band's
      if (f < kFaceCount && d.face_type(f) == FaceType::inflow) {
        open.velocity[b] = d.faces[static_cast<std::size_t>(f)].velocity;
        continue;
      }
      if (i < own_lo || i >= own_hi) continue;
      const uint32_t count = query.gather(i, nbr);
      const bool near_solid = f == kBandBuffer && band_near_solid(w, {P.x[i], P.y[i], P.z[i]});
      double sw = 0, vx = 0, vy = 0, vz = 0;
      for (uint32_t k = 0; k < count; ++k) {
        const uint32_t j = nbr[k];
        if (face[j] >= 0) continue;
        if (near_solid && !band_sees(w, {P.x[i], P.y[i], P.z[i]}, {P.x[j], P.y[j], P.z[j]})) continue;
        const float dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j], dz = P.z[i] - P.z[j];
        const double wij = K.w(std::sqrt(dx * dx + dy * dy + dz * dz));
        sw += wij; vx += wij * P.vx[j]; vy += wij * P.vy[j]; vz += wij * P.vz[j];
      }
      open.velocity[b] = sw > 0 ? Vec3{static_cast<float>(vx / sw), static_cast<float>(vy / sw), static_cast<float>(vz / sw)}
                                : Vec3{P.vx[i], P.vy[i], P.vz[i]};
    }
  }
  if (!with_ghosts) {
    hold_buffers(w);
    return;
  }
  // The owned particles take their velocities, the ghosts their owners'.
  for (std::size_t b = 0; b < open.index.size(); ++b) {
    const uint32_t i = open.index[b];
    if (i >= own_lo && i < own_hi) {
      P.vx[i] = open.velocity[b].x; P.vy[i] = open.velocity[b].y; P.vz[i] = open.velocity[b].z;
    }
  }
  refresh_ghosts(w, {P.vx, P.vy, P.vz});
  for (std::size_t b = 0; b < open.index.size(); ++b) {
    const uint32_t i = open.index[b];
    if (i < own_lo || i >= own_hi) open.velocity[b] = {P.vx[i], P.vy[i], P.vz[i]};
  }
}

void drop_ghost_buffers(WorldState& w) {
  OpenFaces& open = w.open;
  if (!open.active) return;
  const uint32_t lo = w.own_begin, hi = w.own_end;
  std::size_t kept = 0;
  for (std::size_t b = 0; b < open.index.size(); ++b) {
    const uint32_t i = open.index[b];
    if (i < lo || i >= hi) continue;
    open.index[kept] = i - lo;
    open.velocity[kept] = open.velocity[b];
    ++kept;
  }
  open.index.resize(kept);
  open.velocity.resize(kept);
  std::vector<int8_t>& face = w.scratch.buffer_face;
  if (face.size() >= hi) {
    std::move(face.begin() + lo, face.begin() + hi, face.begin());
    face.resize(hi - lo);
  }
}

void hold_buffers(WorldState& w) {
  const OpenFaces& open = w.open;
  if (!open.active) return;
  ParticleView P(w);
  for (std::size_t b = 0; b < open.index.size(); ++b) {
    const uint32_t i = open.index[b];
    P.vx[i] = open.velocity[b].x; P.vy[i] = open.velocity[b].y; P.vz[i] = open.velocity[b].z;
  }
}

void feed_inflow(WorldState& w, double dt) {
  if (!w.open.active) return;
  const DomainDef& d = w.scene.domain;
  const float s = w.scene.solver.particle_spacing;
  const int buffer = static_cast<int>(std::ceil(w.open.depth / s - 1e-4f));
  std::vector<Vec3> points;
  for (int f = 0; f < kFaceCount; ++f) {
    const FaceDef& face = d.faces[static_cast<std::size_t>(f)];
    if (d.face_type(f) != FaceType::inflow) continue;
    const int a = face_axis(f), b = (a + 1) % 3, c = (a + 2) % 3;
    const float inward = face_is_max(f) ? -face.velocity[a] : face.velocity[a];
    if (inward <= 0) continue;
    // The buffer's lattice moves `inward` per second: a new layer enters at
    // its far side each time it has moved one spacing, so how many have
    // entered follows from the time alone.
    const double t0 = w.time, t1 = w.time + dt;
    const auto before = static_cast<int64_t>(std::floor(t0 * inward / s));
    const auto after = static_cast<int64_t>(std::floor(t1 * inward / s));
    // A layer spans the domain's section and, as the fill does (sim/air.cpp),
    // the edges of this buffer beyond the open faces beside it, which are
    // this face's (buffer_face; they are outflows: inflows are on one axis).
    auto span = [&](int axis, int& from, int& to) {
      from = d.is_wall(2 * axis) ? 0 : -buffer;
      to = air_lattice_count(d.max[axis] - d.min[axis], s) + (d.is_wall(2 * axis + 1) ? 0 : buffer);
    };
    int jb, je, kb, ke;
    span(b, jb, je);
    span(c, kb, ke);
    for (int64_t layer = before + 1; layer <= after; ++layer) {
      // Where the layer that entered at t = layer s / inward is at t1.
      const double moved = t1 * inward - static_cast<double>(layer) * s;
      const double depth = (static_cast<double>(buffer) - 0.5) * s - moved;
      const float along = face_is_max(f) ? d.max[a] + static_cast<float>(depth) : d.min[a] - static_cast<float>(depth);
      for (int k = kb; k < ke; ++k) {
        for (int j = jb; j < je; ++j) {
          Vec3 x;
          x[a] = along;
          x[b] = d.min[b] + (static_cast<float>(j) + 0.5f) * s;
          x[c] = d.min[c] + (static_cast<float>(k) + 0.5f) * s;
          points.push_back(x);
        }
      }
    }
    add_air(w, points, face.velocity);
    points.clear();
  }
}

}  // namespace wisp

namespace wisp {

void note_buffer_crossings(WorldState& w) {
  OpenFaces& open = w.open;
  open.refill_at.clear();
  open.refill_velocity.clear();
  if (!open.active) return;
  const DomainDef& d = w.scene.domain;
  ParticleView P(w);
  const std::vector<int8_t>& face = w.scratch.buffer_face;
  // Per face, what left the domain into its buffer this step: only the net
  // inflow is replaced, or particles jittering across the face would each
  // leave a copy behind and pile the buffer up.
  // Spread over processes, the counts are every process's, and the
  // crossings are taken in one process's order: the processes in order.
  uint64_t left[kFaceCount] = {}, entered[kFaceCount] = {};
  for (uint32_t i = 0; i < P.n; ++i) {
    if (face[i] >= 0) continue;
    const int f = buffer_face(d, {P.x[i], P.y[i], P.z[i]});
    if (f >= 0) ++left[f];
  }
  // Air drawn in from the band's buffer is replaced as the band is found
  // anew (sim/air_band.h), not here.
  auto crossed = [&](uint32_t i, int f) {
    if (f >= kFaceCount || d.face_type(f) != FaceType::outflow) return false;
    const Vec3 x{P.x[i], P.y[i], P.z[i]};
    return buffer_face(d, x) < 0 && !past_buffers(d, 0.0f, x);  // neither still in a buffer, nor out
  };
  if (w.part) {
    for (std::size_t b = 0; b < open.index.size(); ++b) {
      const uint32_t i = open.index[b];
      const int f = static_cast<uint8_t>(face[i]);
      if (crossed(i, f)) ++entered[f];
    }
    w.part->sum(left, kFaceCount);
    w.part->prefix(entered, kFaceCount);  // now what the processes before this one took
    for (int f = 0; f < kFaceCount; ++f) left[f] = left[f] > entered[f] ? left[f] - entered[f] : 0;
  }
  for (std::size_t b = 0; b < open.index.size(); ++b) {
    const uint32_t i = open.index[b];
    const int f = static_cast<uint8_t>(face[i]);  // 0..5: i is in a buffer
    if (!crossed(i, f)) continue;
    Vec3 x{P.x[i], P.y[i], P.z[i]};
    if (left[f] > 0) {
      --left[f];  // one that went out stands in for it
      continue;
    }
    const int a = face_axis(f);
    x[a] += face_is_max(f) ? open.depth : -open.depth;
    open.refill_at.push_back(x);
    open.refill_velocity.push_back({P.vx[i], P.vy[i], P.vz[i]});
  }
}

void refill_buffers(WorldState& w) {
  OpenFaces& open = w.open;
  if (w.part && open.active) {
    // Where one process would put them: after every particle, in process
    // order. The last process holds them all, after its own, so that the
    // processes' particles in order are one process's; the next step's
    // exchange takes each to its owner. Each process counts the ids.
    const uint64_t all = w.part->sum(static_cast<uint64_t>(open.refill_at.size()));
    if (all == 0) return;  // most steps: nothing more to agree on
    std::vector<std::byte> mine(open.refill_at.size() * 2 * sizeof(Vec3));
    for (std::size_t k = 0; k < open.refill_at.size(); ++k) {
      std::memcpy(mine.data() + 2 * k * sizeof(Vec3), &open.refill_at[k], sizeof(Vec3));
      std::memcpy(mine.data() + (2 * k + 1) * sizeof(Vec3), &open.refill_velocity[k], sizeof(Vec3));
    }
    const std::vector<std::byte> got = w.part->gather_on_last(mine);
    open.refill_at.clear();
    open.refill_velocity.clear();
    w.alive_elsewhere = static_cast<std::size_t>(w.part->sum(static_cast<uint64_t>(w.particles.size()))) -
                        w.particles.size();
    if (w.part->rank() != w.part->size() - 1) {
      // As many as fit, as the last process's add_air finds (and warns of).
      w.next_id += static_cast<uint32_t>(room_for(w, static_cast<std::size_t>(all), "filling with air"));
      return;
    }
    for (std::size_t k = 0; k < got.size() / (2 * sizeof(Vec3)); ++k) {
      Vec3 x, v;
      std::memcpy(&x, got.data() + 2 * k * sizeof(Vec3), sizeof(Vec3));
      std::memcpy(&v, got.data() + (2 * k + 1) * sizeof(Vec3), sizeof(Vec3));
      open.refill_at.push_back(x);
      open.refill_velocity.push_back(v);
    }
  }
  if (open.refill_at.empty()) return;
  const std::size_t first = w.particles.size();
  const std::size_t added = add_air(w, open.refill_at, {0, 0, 0});
  ParticleView P(w);
  for (std::size_t k = 0; k < added; ++k) {
    const Vec3 v = open.refill_velocity[k];
    P.vx[first + k] = v.x; P.vy[first + k] = v.y; P.vz[first + k] = v.z;
  }
  open.refill_at.clear();
  open.refill_velocity.clear();
}

}  // namespace wisp
