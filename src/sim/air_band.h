#pragma once
// A band of air round the smoke (ambient.air_band): in air mode, only the air
// within that distance of the smoke is simulated, as Ghost SPH (Schechter &
// Bridson 2012) keeps only a band of air round a liquid. Beyond it the air is
// taken to be still and at the ambient state, which is what the domain's far
// air is in a room, so the cost follows the smoke instead of the domain.
//
// The band's outer layer, one kernel support deep, is a buffer as an outflow
// face's is (sim/open_faces.h): it stands at the ambient pressure and moves
// with the air next to it, so the air inside sees a full neighbourhood and
// can leave and be drawn in. Each step starts by finding the band from the
// particles: the smoke's lattice points, the distance of every other point
// from them, air beyond the buffer removed and the band's empty lattice
// points filled with still ambient air. What is in the band follows from the
// particles alone, so a checkpoint needs nothing more.
//
// "Smoke" here is every particle the ambient is not: another composition, or
// air that took up heat, gas or aerosol from it (is_disturbed).

#include <cstdint>
#include <vector>

#include "wisp/vec3.h"

namespace wisp {

struct WorldState;

struct AirBand {
  bool active = false;
  float width = 0;  // m, ambient.air_band
  float depth = 0;  // m, of the buffer beyond it (the open faces' depth)
  // The air fill's lattice (sim/air.h): point (lo + i) along each axis for
  // i < dims, the open faces' buffers included.
  int lo[3] = {0, 0, 0};
  int dims[3] = {0, 0, 0};
  // Per lattice point, the squared distance in spacings to the nearest
  // smoke point, round the colliders (beyond the band's reach, a large number).
  std::vector<float> dist2;
  // Per lattice point: 1 where a collider takes it from the air, else 0
  // (the colliders do not move: load_air.cpp refuses moving ones).
  std::vector<uint8_t> taken;
  std::vector<uint8_t> near_taken;  // 1 within a kernel support of a taken point (band_sees looks no further)
  // Scratch: the distances in tenths of a spacing and the points to visit
  // by distance (air_band.cpp's measure), particles by lattice cell, which
  // particles stay, which points were filled.
  std::vector<uint16_t> steps;
  std::vector<std::vector<uint32_t>> buckets;
  std::vector<uint32_t> cell_start, cell_order, cell, next;
  std::vector<uint8_t> keep, filled;
  std::vector<Vec3> fill;
  float ambient_molar_mass = 0;  // kg/mol, the air composition's
  float disturbed_loading = 0;   // aerosol loading past which air counts as smoke
};

// The buffer code of a particle in the band's buffer (WorldState's
// scratch.buffer_face; 0..5 are the open faces').
constexpr int8_t kBandBuffer = 6;

// Sizes the band's lattice, and trims the fill to the band round the
// particles the world starts with (World's constructor, after the fill and
// the first bursts).
void start_air_band(WorldState& w);
// The band for this step: removes the air beyond it and fills its empty
// lattice points (first in the emit stage, before any particle is added).
void follow_smoke(WorldState& w);
// Whether no collider lies between a and b, as far apart as neighbours: the
// buffer's air takes the velocity of the air it sees, not of the air beyond
// a thin plate.
bool band_sees(const WorldState& w, Vec3 a, Vec3 b);
// Whether a collider lies within a kernel support of a. Where none does,
// band_sees(w, a, b) holds for every neighbour b: a loop over a's neighbours
// asks this once rather than band_sees for each.
bool band_near_solid(const WorldState& w, Vec3 a);
// Whether x lies in the band's buffer (from the distances follow_smoke found).
bool in_band_buffer(const WorldState& w, Vec3 x);

}  // namespace wisp
