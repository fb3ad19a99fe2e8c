#pragma once
// Open faces of the domain in air mode (domain.faces): beyond each outflow or
// inflow face lies a buffer layer one kernel support deep, filled with
// particles, so that the fluid at the face sees a full neighbourhood: no void,
// no pressure shock, no pile-up (the buffer layers of Tafuni et al. 2018).
// Buffer particles move at a velocity the face gives them, not by the forces:
// an inflow's velocity, or at an outflow the fluid's velocity next to them
// (a zero gradient across the face). An inflow's buffer gains a lattice layer
// each time its air has moved one spacing, an outflow's a particle for each
// of its own that enters the domain; particles leave through the buffer's far
// side. Which particles are in a buffer follows from their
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
  // This step's outflow buffer particles that crossed into the domain, and
  // the places beyond them where their replacements enter (refill_buffers).
  std::vector<Vec3> refill_at, refill_velocity;
};

// The open face (0..5, as DomainDef::faces) whose buffer x lies in, or -1
// inside the domain or beyond a wall. A point beyond several open faces (an
// edge or corner of the buffers) is an inflow's, or else the first axis's.
int buffer_face(const DomainDef& d, Vec3 x);
// Whether x is beyond every buffer, or beyond the domain where a face is a wall.
bool past_buffers(const DomainDef& d, float depth, Vec3 x);

// Finds the buffer particles and their velocities (grid stage, after the
// sort). with_ghosts: spread over processes, this grid holds ghosts, which
// take their owners' velocities (every process calls it then).
void update_buffers(WorldState& w, bool with_ghosts);
// Spread over processes: the buffer list of the owned particles alone,
// renumbered as drop_ghosts leaves them.
void drop_ghost_buffers(WorldState& w);
// Puts the buffer particles' velocities back after a stage changed them.
void hold_buffers(WorldState& w);
// New inflow layers for [time, time + dt) (emit stage).
void feed_inflow(WorldState& w, double dt);
// An outflow face lets air in as well as out: a buffer particle that has
// crossed into the domain is replaced by one a buffer's depth further out,
// at its velocity, so the buffer stays full where the flow enters (Tafuni et
// al. 2018 do the same), less as many as went out through the face in the
// same step. note_buffer_crossings (after the positions move,
// while this step's buffer list still names the particles) finds them;
// refill_buffers (at the step's end, after retirement) adds them, so that no
// step leaves work for the next and a checkpoint holds everything.
void note_buffer_crossings(WorldState& w);
void refill_buffers(WorldState& w);

}  // namespace wisp
