// Fuzz target: the PLY reader (parse_ply_header, behind read_ply and
// read_frame, and the resume check's whole-file test). Every input goes to
// both readers, which must agree: both accept it or both refuse it (the
// frame reader also refuses a core attribute of the wrong type), with the
// same rows, an invalid_input error naming the file, and each reader's own
// "damaged ... file" message. A frame that loads must write and read back
// to the same rows.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "wisp/frames.h"
#include "wisp/io.h"
#include "wisp/scene_load.h"
#include "wisp/world.h"

namespace {

constexpr const char* kPath = "fuzz.ply";

void refused(const wisp::Error& e, std::string_view message_start) {
  if (e.kind != wisp::Error::Kind::invalid_input || e.where != kPath) std::abort();
  if (e.message.rfind(message_start, 0) != 0 || e.message.size() <= message_start.size()) std::abort();
}

}  // namespace

// Seeds: a frame of a small run a few steps in, and a deposition map.
std::vector<std::string> wisp_fuzz_seeds() {
  auto scene = wisp::parse_scene(R"({
    "name": "fuzz",
    "domain": {"min": [0, 0, 0], "max": [0.2, 0.2, 0.2], "boundary": "closed"},
    "solver": {"particle_spacing": 0.02},
    "compositions": {"smoke": {"preset": "wood_smoke"}},
    "emitters": [{"composition": "smoke", "mode": "burst",
                  "shape": {"type": "box", "center": [0.1, 0.06, 0.1], "size": [0.06, 0.04, 0.06]}}],
    "output": {"frames": 1}
  })", "fuzz scene");
  if (!scene) std::abort();
  auto compiled = wisp::compile_scene(*scene);
  if (!compiled) std::abort();
  wisp::World world(*compiled);
  for (int i = 0; i < 3; ++i) {
    if (world.step(world.stable_dt())) std::abort();
  }
  std::vector<std::vector<wisp::DepositPoint>> maps(2);
  maps[0].push_back({{0.1f, 0.0f, 0.1f}, 1e-6});
  maps[1].push_back({{0.0f, 0.1f, 0.1f}, 2e-6});
  return {wisp::encode_ply(world.particles()), wisp::encode_deposits_ply(maps)};
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const auto table = wisp::decode_ply(bytes, kPath);
  const auto frame = wisp::decode_frame(bytes, kPath);
  const auto layout = wisp::parse_ply_header(bytes);
  const bool whole = layout && !wisp::check_ply_size(*layout, size);
  if (whole != static_cast<bool>(table)) std::abort();
  if (!table) {
    refused(table.error(), "damaged PLY file: ");
    if (frame) std::abort();
    refused(frame.error(), "damaged frame file: ");
    return 0;
  }
  if (table->values.size() != table->rows * table->names.size()) std::abort();
  if (!frame) {
    // The one refusal the table reader does not make.
    refused(frame.error(), "damaged frame file: attribute ");
    return 0;
  }
  if (frame->size() != table->rows) std::abort();
  for (const std::string& name : table->names) {
    if (frame->find(name) == frame->attributes().size()) std::abort();
  }
  const auto again = wisp::decode_frame(wisp::encode_ply(*frame), kPath);
  if (!again || again->size() != frame->size()) std::abort();
  return 0;
}
