// Fuzz target: the checkpoint reader and the state it restores. The first
// byte picks what the rest is: 0, a checkpoint file (header, checksum, state);
// 1, the state alone, framed here with a correct checksum so that the fuzzer
// reaches World::load_state rather than stopping at the checksum; 2, a
// checkpoint file whose checksum is made right here for whatever header and
// state it has, so that every header field (version, frame, fingerprint,
// size) is tried past the checksum. A state that loads must step without
// crashing and leave only finite positions.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "wisp/io.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace {

// A small closed box with a burst and a continuous source of two
// compositions, so that every per-particle table is in use.
constexpr const char* kScene = R"({
  "name": "fuzz",
  "domain": {"min": [0, 0, 0], "max": [0.2, 0.2, 0.2], "boundary": "closed"},
  "solver": {"particle_spacing": 0.02},
  "compositions": {"smoke": {"preset": "wood_smoke"}, "fog": {"preset": "dry_ice_fog"}},
  "emitters": [
    {"composition": "smoke", "mode": "burst", "shape": {"type": "box", "center": [0.1, 0.06, 0.1], "size": [0.08, 0.06, 0.08]}},
    {"composition": "fog", "shape": {"type": "sphere", "center": [0.1, 0.15, 0.1], "radius": 0.02}, "rate": 500}
  ],
  "output": {"frames": 2}
})";

const std::shared_ptr<const wisp::CompiledScene>& compiled() {
  static const std::shared_ptr<const wisp::CompiledScene> s = [] {
    auto loaded = wisp::parse_scene(kScene, "fuzz scene");
    using Compiled = wisp::Expected<std::shared_ptr<const wisp::CompiledScene>>;
    const Compiled built = loaded ? wisp::compile_scene(*loaded) : Compiled(loaded.error());
    if (!built) {
      std::fprintf(stderr, "%s\n", built.error().text().c_str());
      std::abort();
    }
    return *built;
  }();
  return s;
}

const wisp::SceneDef& scene() { return compiled()->def(); }

}  // namespace

// Seeds for the corpus: a real checkpoint and a real state, a few steps in.
std::vector<std::string> wisp_fuzz_seeds() {
  wisp::World world(compiled());
  for (int i = 0; i < 5; ++i) {
    if (world.step(world.stable_dt())) std::abort();
  }
  const std::string state = world.save_state();
  std::vector<std::string> seeds(3);
  seeds[0].push_back('\0');
  seeds[0].append(wisp::encode_checkpoint(3, wisp::scene_fingerprint(scene()), state));
  seeds[1].push_back('\1');
  seeds[1].append(state);
  seeds[2].push_back('\2');
  seeds[2].append(wisp::encode_checkpoint(3, wisp::scene_fingerprint(scene()), state));
  return seeds;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const uint64_t fingerprint = wisp::scene_fingerprint(scene());
  std::string state;
  if (data[0] == 0 || data[0] == 2) {
    std::string file(rest);
    if (data[0] == 2 && file.size() >= 40) {
      const uint64_t sum = wisp::checkpoint_checksum(file);
      std::memcpy(file.data() + 32, &sum, sizeof sum);
    }
    auto cp = wisp::decode_checkpoint(file, fingerprint, "fuzz.wisp");
    if (!cp) return 0;
    if (cp->frame < 0) std::abort();  // a frame no run can resume from
    state = std::move(cp->state);
  } else {
    state = std::string(rest);
  }
  wisp::World world(compiled());
  if (world.load_state(state)) return 0;
  if (world.step(world.stable_dt())) return 0;  // a diverged state is reported, which is fine
  const wisp::Particles& P = world.particles();
  for (wisp::AttrId a : {P.core().x, P.core().y, P.core().z}) {
    for (float v : P.f32(a)) {
      if (!std::isfinite(v)) std::abort();
    }
  }
  return 0;
}
