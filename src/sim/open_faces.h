#pragma once
// Open faces of the domain in air mode (domain.faces): beyond each outflow or
// inflow face lies a buffer layer one kernel support deep, filled with
// particles, so that the fluid at the face sees a full neighbourhood: no void,
// no pressure shock, no pile-up (the buffer layers of Tafuni et al. 2018).
// Buffer particles move at a velocity the face gives them, not by the forces:
// an inflow's velocity, or at an outflow the fluid's velocity next to them
// (a zero gradient across the face). An inflow's buffer gains a lattice layer
// each time its air has moved one spacing; particles leave through the
// buffer's far side. Which particles are in a buffer follows from their
// position alone, so a checkpoint needs nothing more.

#include <cstdint>
#include <vector>

#include "wisp/scene.h"
#include "wisp/vec3.h"

namespace wisp {

struct WorldState;

struct OpenFaces {
  bool active = false;          // air mode with an outflow or inflow face
  float depth = 0;              // m, of the buffer layers (the kernel support)
  std::vector<uint32_t> index;  // the buffer particles this step (sorted order)
  std::vector<Vec3> velocity;   // and the velocity each moves at
};

// The open face (0..5, as DomainDef::faces) whose buffer x lies in, or -1
// inside the domain or beyond a wall.
int buffer_face(const DomainDef& d, Vec3 x);
// Whether x is beyond every buffer, or beyond the domain where a face is a wall.
bool past_buffers(const DomainDef& d, float depth, Vec3 x);

// Finds the buffer particles and their velocities (grid stage, after the sort).
void update_buffers(WorldState& w);
// Puts the buffer particles' velocities back after a stage changed them.
void hold_buffers(WorldState& w);
// New inflow layers for [time, time + dt) (emit stage).
void feed_inflow(WorldState& w, double dt);

}  // namespace wisp
