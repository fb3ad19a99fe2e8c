#pragma once
// What one drawn picture needs of the simulation, copied out of it whole: the
// sim thread (or the playback loader) fills a Snapshot and publishes it; the
// render thread only ever reads a complete, published one, so drawing never
// waits for a step and never sees particles half-way through one.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "wisp/geometry.h"
#include "wisp/particles.h"
#include "wisp/profile.h"
#include "wisp/scene.h"

namespace wisp::viewer {

struct Range {
  float lo = 0, hi = 0;
};

// One per-particle scalar a snapshot keeps. It keeps every float attribute
// the registry exports (those of the frame files) and the speed, so that
// changing what colours the particles needs no new snapshot.
struct ScalarField {
  std::string name;           // the attribute's, or "speed"
  std::string unit;           // the registry's (attr_unit)
  std::vector<float> values;  // per particle
  Range range;                // over the particles
};

struct Snapshot {
  uint64_t serial = 0;         // increases with every publication
  double time = 0;             // s, simulated
  int frame = 0;               // the output frame: reached (live) or shown (playback)
  uint64_t steps = 0;
  double last_dt = 0;          // s
  std::size_t count = 0;       // particles
  std::vector<float> position;                         // x y z per particle, m
  // "speed", then the exported float attributes in registry order.
  std::vector<ScalarField> scalars;
  // Per particle, RGBA8 (r in the low byte): the colour of the aerosol it
  // carries, or of its composition, and how visible it is (render/preview.cpp's rule).
  std::vector<uint32_t> composition_rgba;
  // Air mode: per particle, 1 for the air the domain is filled with (hidden
  // unless the panel asks for it); empty in smoke-only scenes.
  std::vector<uint8_t> air;
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};                       // m, bounds of the particles
  std::vector<ColliderPlacement> placements;           // per collider, at `time`
  Profile profile;             // accumulated since the world was built
  double steps_per_second = 0; // wall clock, recent
  double mean_neighbours = 0;

  // The scalar of that name, or null.
  const ScalarField* scalar(std::string_view name) const;
};

// Copies what drawing needs of the particles into `out`, reusing its
// storage; the composition colours follow `scene`.
void fill_particles(const Particles& particles, const SceneDef& scene, Snapshot& out);

// The latest published snapshot, and a small pool the producer refills so
// that steady publication allocates nothing once the vectors have grown.
class SnapshotChannel {
 public:
  // A snapshot nobody is reading to fill (a fresh one if all are in use).
  std::shared_ptr<Snapshot> acquire();
  // Makes `s` the latest; the previous latest returns to the pool once the
  // reader lets go of it.
  void publish(std::shared_ptr<Snapshot> s);
  // The latest published snapshot, or null before the first.
  std::shared_ptr<const Snapshot> latest() const;

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<Snapshot> latest_;
  std::vector<std::shared_ptr<Snapshot>> pool_;
  uint64_t serial_ = 0;
};

}  // namespace wisp::viewer
