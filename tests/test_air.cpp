// Air mode (ambient.air): the domain filled with air particles, smoke moving
// through them, open faces with buffer layers. Checks the loader's refusals,
// the fill, still air staying still, bursts replacing the air they fill, the
// smoke's end as air, an inflow's wind through the domain, and the added
// mass that the air gives a light parcel, which smoke-only mode lacks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/kernel.h"
#include "support.h"
#include "wisp/io.h"
#include "wisp/render.h"
#include "wisp/world.h"

namespace wisp {
namespace {

using Json = nlohmann::json;
using test::scene_from;

// A closed box of still air, 0.3 m a side at 2 cm spacing (3375 particles).
Json closed_box() {
  return Json::parse(R"({
    "domain": {"min": [0, 0, 0], "max": [0.3, 0.3, 0.3], "boundary": "closed"},
    "ambient": {"air": true, "temperature": 293.15},
    "solver": {"particle_spacing": 0.02, "viscosity": 0.0, "cooling_rate": 0, "thermal_diffusivity": 0,
               "vorticity_confinement": 0, "turbulence": {"amplitude": 0}, "time_step": {"max": 0.004}},
    "compositions": {"smoke": {"color": [0.8, 0.8, 0.8]}},
    "emitters": []
  })");
}

using test::pointer_of;

Error error_of(const Json& scene) { return test::rejection_of(scene.dump()); }

int composition_index(const SceneDef& s, const std::string& name) {
  for (std::size_t c = 0; c < s.compositions.size(); ++c) {
    if (s.compositions[c].name == name) return static_cast<int>(c);
  }
  return -1;
}

std::size_t count_of(const Particles& P, int composition) {
  const auto comp = P.u8(P.core().composition);
  std::size_t n = 0;
  for (std::size_t i = 0; i < P.size(); ++i) n += comp[i] == composition ? 1 : 0;
  return n;
}

double max_speed(const Particles& P) {
  const auto& c = P.core();
  double v = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double vx = P.f32(c.vx)[i], vy = P.f32(c.vy)[i], vz = P.f32(c.vz)[i];
    v = std::max(v, std::sqrt(vx * vx + vy * vy + vz * vz));
  }
  return v;
}

// ---------------------------------------------------------------------------
// The loader

TEST(AirLoad, RefusesTheKeysTheAirReplacesNamingWhereAndWhy) {
  struct Case {
    const char* pointer;
    Json value;
  };
  const Case cases[] = {{"/ambient/wind", Json::array({1, 0, 0})},
                        {"/solver/drag", 0.5},
                        {"/solver/buoyancy_scale", 2.0},
                        {"/compositions/smoke/entrainment", 0.1}};
  for (const Case& c : cases) {
    Json j = closed_box();
    j[Json::json_pointer(c.pointer)] = c.value;
    const Error e = error_of(j);
    EXPECT_EQ(e.kind, Error::Kind::invalid_input) << c.pointer;
    EXPECT_EQ(pointer_of(e), c.pointer);
    EXPECT_NE(e.message.find("air mode"), std::string::npos) << e.message;
  }
  // At their neutral values, as scene.resolved.json writes them, they are
  // accepted: a resolved air scene loads again, unchanged.
  {
    Json j = closed_box();
    j["ambient"]["wind"] = {0, 0, 0};
    j["solver"]["drag"] = 0;
    j["solver"]["buoyancy_scale"] = 1;
    j["compositions"]["smoke"]["entrainment"] = 0;
    const SceneDef s = scene_from(j.dump());
    const std::string resolved = scene_to_json(s);
    const SceneDef again = scene_from(resolved);
    EXPECT_EQ(scene_to_json(again), resolved);
  }
  // The same keys are fine without air.
  Json j = closed_box();
  j["ambient"]["air"] = false;
  j["solver"]["drag"] = 0.5;
  j["ambient"]["wind"] = {1, 0, 0};
  EXPECT_TRUE(static_cast<bool>(parse_scene(j.dump())));
}

TEST(AirLoad, RefusesAContinuousEmitterInAClosedDomain) {
  Json j = closed_box();
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "continuous", "rate": 100,
      "shape": {"type": "disc", "center": [0.15, 0.05, 0.15], "radius": 0.05, "normal": [0, 1, 0]}}])");
  const Error e = error_of(j);
  EXPECT_EQ(pointer_of(e), "/emitters/0");
  EXPECT_NE(e.message.find("outflow"), std::string::npos) << e.message;
  // With an outflow face the air it displaces has somewhere to go.
  j["domain"]["faces"] = {{"y_max", "outflow"}};
  EXPECT_TRUE(static_cast<bool>(parse_scene(j.dump()))) << parse_scene(j.dump()).error().text();
}

// A container's outside is solid: an outflow face of the domain does not
// open it. The scene that blew up this way (a bottle container with an
// emitter inside, diverging at 0.49 s) is now scenes/closed_bottle_air.json,
// a shell open at its neck.
TEST(AirLoad, RefusesAContinuousEmitterInAContainer) {
  Json j = closed_box();
  j["domain"]["faces"] = {{"y_max", "outflow"}};
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "continuous", "rate": 100,
      "shape": {"type": "disc", "center": [0.15, 0.05, 0.15], "radius": 0.02, "normal": [0, 1, 0]}}])");
  j["colliders"] = Json::parse(R"([{"role": "container",
      "shape": {"type": "cylinder", "center": [0.15, 0.1, 0.15], "radius": 0.08, "height": 0.18}}])");
  const Error e = error_of(j);
  EXPECT_EQ(pointer_of(e), "/emitters/0");
  EXPECT_NE(e.message.find("container /colliders/0"), std::string::npos) << e.message;
  // A burst in it adds nothing over the run; an obstacle shell open at the top lets the gas out.
  j["emitters"][0]["mode"] = "burst";
  EXPECT_TRUE(static_cast<bool>(parse_scene(j.dump()))) << parse_scene(j.dump()).error().text();
  j["emitters"][0]["mode"] = "continuous";
  j["colliders"] = Json::parse(R"([{"shape": {"type": "shell", "open": "+y", "children": [
      {"type": "cylinder", "center": [0.15, 0.1, 0.15], "radius": 0.08, "height": 0.18}]}}])");
  EXPECT_TRUE(static_cast<bool>(parse_scene(j.dump()))) << parse_scene(j.dump()).error().text();
}

// Obstacles can close a space too: a closed shell round a continuous
// emitter, in a domain open at its top, leaves the gas nowhere to go. Found
// once the colliders are built (compile_scene), by flooding the air's
// lattice from the emitter.
TEST(AirLoad, RefusesAContinuousEmitterThatObstaclesCloseIn) {
  Json j = closed_box();
  j["solver"]["particle_spacing"] = 0.01;  // a shell's opening several spacings across
  j["domain"]["faces"] = {{"y_max", "outflow"}};
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "continuous", "rate": 100,
      "shape": {"type": "disc", "center": [0.15, 0.08, 0.15], "radius": 0.02, "normal": [0, 1, 0]}}])");
  j["colliders"] = Json::parse(R"([{"shape": {"type": "shell", "children": [
      {"type": "cylinder", "center": [0.15, 0.12, 0.15], "radius": 0.08, "height": 0.18}]}}])");
  auto compile = [](const Json& scene) {
    auto def = parse_scene(scene.dump());
    EXPECT_TRUE(static_cast<bool>(def)) << def.error().text();
    return compile_scene(*def, "s.json");
  };
  auto closed = compile(j);
  ASSERT_FALSE(static_cast<bool>(closed));
  EXPECT_EQ(closed.error().kind, Error::Kind::invalid_input);
  EXPECT_EQ(closed.error().where, "s.json: /emitters/0");
  EXPECT_NE(closed.error().message.find("nowhere to go"), std::string::npos) << closed.error().message;
  // Open at its top, porous, or with the emitter outside it, the gas gets out.
  Json open = j;
  open["colliders"][0]["shape"]["open"] = "+y";
  EXPECT_TRUE(static_cast<bool>(compile(open))) << compile(open).error().text();
  Json porous = j;
  porous["colliders"][0]["material"] = "charcoal_filter";
  EXPECT_TRUE(static_cast<bool>(compile(porous))) << compile(porous).error().text();
  Json outside = j;
  outside["emitters"][0]["shape"]["center"] = {0.03, 0.05, 0.03};
  EXPECT_TRUE(static_cast<bool>(compile(outside))) << compile(outside).error().text();
  // A burst adds nothing over the run.
  Json burst = j;
  burst["emitters"][0]["mode"] = "burst";
  EXPECT_TRUE(static_cast<bool>(compile(burst))) << compile(burst).error().text();
}

TEST(AirLoad, InflowFacesNeedAirAnInwardVelocityAndAnOutflow) {
  Json j = closed_box();
  j["domain"]["faces"] = Json::parse(R"({"x_min": {"type": "inflow", "velocity": [0.5, 0, 0]}, "x_max": "outflow"})");
  ASSERT_TRUE(static_cast<bool>(parse_scene(j.dump()))) << parse_scene(j.dump()).error().text();

  Json no_air = j;
  no_air["ambient"]["air"] = false;
  EXPECT_EQ(pointer_of(error_of(no_air)), "/domain/faces/x_min");

  Json outward = j;
  outward["domain"]["faces"]["x_min"]["velocity"] = {-0.5, 0, 0};
  EXPECT_EQ(pointer_of(error_of(outward)), "/domain/faces/x_min/velocity");

  Json no_outflow = j;
  no_outflow["domain"]["faces"]["x_max"] = "wall";
  const Error e = error_of(no_outflow);
  EXPECT_EQ(pointer_of(e), "/domain/faces/x_min");
  EXPECT_NE(e.message.find("outflow"), std::string::npos) << e.message;

  Json two_axes = j;
  two_axes["domain"]["faces"]["y_min"] = Json::parse(R"({"type": "inflow", "velocity": [0, 0.5, 0]})");
  const Error both = error_of(two_axes);
  EXPECT_EQ(pointer_of(both), "/domain/faces/y_min");
  EXPECT_NE(both.message.find("edge"), std::string::npos) << both.message;

  Json bad_type = j;
  bad_type["domain"]["faces"]["x_max"] = "door";
  EXPECT_EQ(pointer_of(error_of(bad_type)), "/domain/faces/x_max");

  Json bad_face = j;
  bad_face["domain"]["faces"]["w_max"] = "wall";
  EXPECT_EQ(pointer_of(error_of(bad_face)), "/domain/faces/w_max");
}

TEST(AirLoad, AddsTheAirCompositionAndTurnsOffTheModelsItReplaces) {
  const SceneDef s = scene_from(closed_box().dump());
  EXPECT_TRUE(s.ambient.air);
  const int air = s.air_composition();
  ASSERT_GE(air, 0);
  EXPECT_EQ(s.compositions[static_cast<std::size_t>(air)].name, kAirComposition);
  EXPECT_FLOAT_EQ(s.compositions[static_cast<std::size_t>(air)].aerosol.loading, 0.0f);
  EXPECT_EQ(s.solver.drag, 0.0f);
  EXPECT_EQ(s.solver.pressure_solver, PressureSolver::dfsph);
}

// ---------------------------------------------------------------------------
// The engine

TEST(Air, FillsTheFreeVolumeAtTheSolversSpacing) {
  Json j = closed_box();
  j["colliders"] = Json::parse(R"([{"shape": {"type": "box", "center": [0.15, 0.1, 0.15], "size": [0.1, 0.2, 0.1]}}])");
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  const double s3 = std::pow(0.02, 3.0);
  const double free_volume = 0.3 * 0.3 * 0.3 - 0.1 * 0.2 * 0.1;
  const auto n = static_cast<double>(count_of(w.particles(), s.air_composition()));
  // One particle per spacing cube; the solid's surface cells are left out
  // within half a spacing, so the count is a little under.
  EXPECT_NEAR(n, free_volume / s3, 0.03 * free_volume / s3);
  EXPECT_EQ(n, static_cast<double>(w.particles().size()));
}

// Still air in a closed box, 1 s: below the validation's 1 mm/s (which
// docs/validation.md asks of a 1 m box over 10 s), and density at rest
// throughout, walls, floor and ceiling included. The domain's walls stand in
// for the air's lattice exactly (physics/lattice_walls.h); with the walls'
// plane integrals the box's corners stirred it at 4 mm/s within the second.
TEST(Air, StillAirInAClosedBoxStaysStill) {
  const SceneDef s = scene_from(closed_box().dump());
  World w(test::compiled(s));
  ASSERT_FALSE(w.advance_to(1.0));
  const Particles& P = w.particles();
  EXPECT_LT(max_speed(P), 1e-3) << "m/s";
  // Rest: the lattice's own number density (the solver's), times the mass.
  const double delta0 = lattice_number_density(CubicSpline(s.solver.h()), s.solver.particle_spacing);
  const auto rho = P.f32(P.core().density);
  const auto m = P.f32(P.find("mass"));
  const auto y = P.f32(P.core().y);
  double err = 0, floor = 0, ceiling = 0;
  int nf = 0, nc = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double r = rho[i] / (m[i] * delta0) - 1.0;
    err += std::abs(r);
    if (y[i] < 0.02) floor += r, ++nf;
    if (y[i] > 0.28) ceiling += r, ++nc;
  }
  err /= static_cast<double>(P.size());
  std::printf("still air after 1 s: max speed %.2e m/s, mean |density error| %.2e, floor %.2e, ceiling %.2e\n",
              max_speed(P), err, floor / nf, ceiling / nc);
  EXPECT_LT(err, 1e-3);
  EXPECT_LT(std::abs(floor / nf), 0.01);
  EXPECT_LT(std::abs(ceiling / nc), 0.01);
}

// The same box open at its top (an outflow face): nothing holds the air in
// but its own pressure. Conjugate gradients at the particles' scale made a
// box like it reach 1.2 m/s in 0.5 s; the push-only solve alone let it drift
// out of the top at 4.6 mm/s (1.5 % of it in 1 s). With the coarse
// correction all of it stays, and with the walls standing in for the lattice
// exactly it stays below 1 mm/s (3.4 cm/s with their plane integrals).
TEST(Air, StillAirInABoxOpenAtItsTopStaysStillAndStays) {
  Json j = closed_box();
  j["domain"]["faces"] = {{"y_max", "outflow"}};
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  const auto inside = [&] {
    const Particles& P = w.particles();
    const auto y = P.f32(P.core().y);
    std::size_t n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) n += y[i] <= 0.3f ? 1 : 0;
    return n;
  };
  const std::size_t before = inside();
  ASSERT_FALSE(w.advance_to(1.0));
  std::printf("open at the top, after 1 s: max speed %.2e m/s, %zu particles inside of %zu\n", max_speed(w.particles()),
              inside(), before);
  EXPECT_LT(max_speed(w.particles()), 1e-3) << "m/s";
  EXPECT_NEAR(static_cast<double>(inside()), static_cast<double>(before), 0.005 * static_cast<double>(before));
}

// Open on several sides: the buffers of neighbouring open faces meet along
// the box's edges, and the edges and corners beyond two or three open faces
// are filled too. Left empty, the air next to them missed part of its
// neighbours: open on four sides, the box stirred at 5 cm/s within 0.2 s,
// open on two adjacent ones at 3 cm/s. Open on five or six, it grew from the
// float's rounding to 0.1-0.4 m/s within 0.4 s with the coarse correction
// applied whole (sim/pressure_solve.cpp).
TEST(Air, StillAirOpenOnSeveralSidesStaysStillAndStays) {
  const std::vector<std::vector<const char*>> cases = {{"x_max", "y_max"},
                                                       {"x_max", "y_max", "z_max"},
                                                       {"x_min", "x_max", "z_min", "z_max"},
                                                       {"x_min", "x_max", "y_max", "z_min", "z_max"},
                                                       {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"}};
  for (const auto& faces : cases) {
    Json j = closed_box();
    std::string named;
    for (const char* f : faces) {
      j["domain"]["faces"][f] = "outflow";
      named += std::string(named.empty() ? "" : ", ") + f;
    }
    const SceneDef s = scene_from(j.dump());
    World w(test::compiled(s));
    const auto inside = [&] {
      const Particles& P = w.particles();
      const auto x = P.f32(P.core().x), y = P.f32(P.core().y), z = P.f32(P.core().z);
      std::size_t n = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        n += x[i] >= 0 && x[i] <= 0.3f && y[i] >= 0 && y[i] <= 0.3f && z[i] >= 0 && z[i] <= 0.3f ? 1 : 0;
      }
      return n;
    };
    const std::size_t before = inside();
    ASSERT_FALSE(w.advance_to(1.0)) << named;
    std::printf("open at %s, after 1 s: max speed %.2e m/s, %zu particles inside of %zu\n", named.c_str(),
                max_speed(w.particles()), inside(), before);
    EXPECT_LT(max_speed(w.particles()), 1e-3) << named << ": m/s";
    EXPECT_EQ(inside(), before) << named;
  }
}

// Wind from an inflow face beside an outflow face of an earlier axis: the
// edge of the buffers beyond both is the inflow's, and its layers span it,
// so the edge holds as many as the same width of the inflow's buffer beside
// it as the wind blows through (two or three layers, as they enter). Given to
// the outflow, the first axis's, it was filled at the start and then drained
// at the wind's speed, a buffer's depth in 0.2 s.
TEST(Air, AnInflowFeedsTheEdgeItSharesWithAnOutflow) {
  Json j = closed_box();
  j["domain"]["faces"] =
      Json::parse(R"({"x_min": "outflow", "z_min": {"type": "inflow", "velocity": [0, 0, 0.3]}, "z_max": "outflow"})");
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  const float depth = 3 * s.solver.particle_spacing;  // the buffer: one support, 1.5 h
  const auto count = [&](float x_lo, float x_hi) {
    const Particles& P = w.particles();
    const auto x = P.f32(P.core().x), z = P.f32(P.core().z);
    std::size_t n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) n += x[i] >= x_lo && x[i] < x_hi && z[i] < 0 ? 1 : 0;
    return n;
  };
  for (const double t : {0.25, 0.5, 0.75, 1.0}) {
    ASSERT_FALSE(w.advance_to(t));
    const std::size_t edge = count(-depth, 0.0f), beside = count(0.0f, depth);
    std::printf("at %.2f s: %zu particles in the edge beyond x_min and z_min, %zu beside it\n", t, edge, beside);
    EXPECT_GT(beside, 0u);
    EXPECT_EQ(edge, beside) << "at " << t << " s";
  }
}

// Air crossing a domain through two outflow faces: the upstream face lets it
// in. Each buffer particle that enters the domain is replaced a buffer's
// depth further out, so the buffer stays full; without that, it emptied in
// depth / speed (0.3 s here) and a void followed the air in.
TEST(Air, AnOutflowFaceLetsAirInWhereTheFlowEnters) {
  Json j = closed_box();
  j["domain"]["faces"] = {{"x_min", "outflow"}, {"x_max", "outflow"}};
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  {
    Particles& P = w.edit_particles();
    for (float& v : P.f32(P.core().vx)) v = 0.2f;
  }
  const auto inside = [&] {
    const Particles& P = w.particles();
    const auto x = P.f32(P.core().x);
    std::size_t n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) n += x[i] >= 0 && x[i] <= 0.3f ? 1 : 0;
    return n;
  };
  const std::size_t before = inside();
  ASSERT_FALSE(w.advance_to(0.6));
  std::printf("air crossing at 0.2 m/s, after 0.6 s: %zu particles inside of %zu\n", inside(), before);
  EXPECT_NEAR(static_cast<double>(inside()), static_cast<double>(before), 0.02 * static_cast<double>(before));
}

// A checkpoint holds the particles in an open face's buffer, outside the
// domain by design: a world restored from it goes on as the one that wrote
// it, bit for bit. (Restoring once refused them as lying outside the domain,
// so no air-mode run with an open face could resume.)
TEST(Air, AWorldWithAnOpenFaceResumesFromItsStateBitForBit) {
  Json j = closed_box();
  j["domain"]["faces"] = {{"y_max", "outflow"}};
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "burst", "temperature": 400, "lifetime": 100,
      "shape": {"type": "sphere", "center": [0.15, 0.1, 0.15], "radius": 0.05}}])");
  const auto scene = test::compiled(scene_from(j.dump()));
  World a(scene);
  ASSERT_FALSE(a.advance_to(0.05));
  const Particles& P = a.particles();
  const auto y = P.f32(P.core().y);
  ASSERT_GT(*std::max_element(y.begin(), y.end()), 0.3f + 0.02f) << "the buffer reaches past a spacing's slack";
  World b(scene);
  const Status restored = b.load_state(a.save_state());
  ASSERT_FALSE(restored) << restored->message;
  ASSERT_FALSE(a.advance_to(0.1));
  ASSERT_FALSE(b.advance_to(0.1));
  EXPECT_TRUE(a.save_state() == b.save_state());
}

TEST(Air, ABurstReplacesTheAirInsideItsShape) {
  Json j = closed_box();
  const std::size_t before = World(test::compiled(scene_from(j.dump()))).particles().size();
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "burst", "temperature": 293.15, "lifetime": 100,
      "shape": {"type": "box", "center": [0.15, 0.15, 0.15], "size": [0.1, 0.1, 0.1]}}])");
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  ASSERT_FALSE(w.step(0.002));
  const Particles& P = w.particles();
  const std::size_t smoke = count_of(P, composition_index(s, "smoke"));
  EXPECT_NEAR(static_cast<double>(smoke), 125.0, 30.0);  // (0.1 / 0.02)^3
  // As many particles as before, give or take the shape's edge: no overlap.
  EXPECT_NEAR(static_cast<double>(P.size()), static_cast<double>(before), 0.25 * static_cast<double>(smoke));
}

// The smallest distance between two particles, over spacing (brute force:
// the test boxes hold a few thousand).
double closest_pair(const Particles& P, double spacing) {
  const auto& c = P.core();
  const auto x = P.f32(c.x), y = P.f32(c.y), z = P.f32(c.z);
  double d2 = 1e30;
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (std::size_t j = i + 1; j < P.size(); ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      d2 = std::min(d2, dx * dx + dy * dy + dz * dz);
    }
  }
  return std::sqrt(d2) / spacing;
}

// Wherever its shape lies, a burst stands where the air it replaces stood:
// its own lattice, centred on the shape, lay half a spacing off the air's
// for a box centred between the air's points (or a sphere's centre there),
// and its particles stood half a spacing from the air's at the shape's faces,
// a quarter over the rest density (a fan scene's burst blew the air to 1 m/s
// at its start), or left holes (a thermal's sphere 23 particles short of the
// 280 air particles it took out).
TEST(Air, ABurstTakesTheAirsPlacesWhereverItsShapeLies) {
  const Json j = closed_box();
  const std::size_t before = World(test::compiled(scene_from(j.dump()))).particles().size();
  for (const char* shape : {R"({"type": "box", "center": [0.16, 0.15, 0.14], "size": [0.1, 0.1, 0.1]})",
                            R"({"type": "box", "center": [0.15, 0.15, 0.15], "size": [0.1, 0.1, 0.1]})",
                            R"({"type": "sphere", "center": [0.15, 0.15, 0.15], "radius": 0.06})",
                            R"({"type": "sphere", "center": [0.16, 0.13, 0.15], "radius": 0.05})",
                            R"({"type": "disc", "center": [0.16, 0.1, 0.15], "radius": 0.05, "normal": [0, 1, 0]})"}) {
    SCOPED_TRACE(shape);
    Json k = j;
    k["emitters"] = Json::array({Json{{"composition", "smoke"}, {"mode", "burst"}, {"temperature", 293.15},
                                      {"lifetime", 100}, {"shape", Json::parse(shape)}}});
    const SceneDef s = scene_from(k.dump());
    World w(test::compiled(s));
    const Particles& P = w.particles();
    EXPECT_GT(count_of(P, composition_index(s, "smoke")), 10u);
    EXPECT_EQ(P.size(), before);  // one for each air particle it took out
    EXPECT_GT(closest_pair(P, s.solver.particle_spacing), 0.999);
  }
}

// A collider moving through the air pushes it aside through the pressure
// solves, which see the wall's velocity: taken as resting, the wall came up
// on the air ahead of it before they saw it, and the air there stood 1.3 to
// 1.6 % over its rest density.
TEST(Air, AMovingColliderPushesTheAirAsideWithoutCompressingIt) {
  Json j = closed_box();
  j["domain"]["max"] = Json::array({0.5, 0.3, 0.3});
  j["colliders"] = Json::parse(R"([{"shape": {"type": "box", "center": [0.12, 0.15, 0.15], "size": [0.08, 0.08, 0.08]},
                                     "motion": {"velocity": [0.2, 0, 0]}}])");
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  const double delta0 = lattice_number_density(CubicSpline(s.solver.h()), s.solver.particle_spacing);
  for (const double t : {0.1, 0.2}) {
    ASSERT_FALSE(w.advance_to(t));
    const Particles& P = w.particles();
    const auto rho = P.f32(P.core().density), m = P.f32(P.find("mass"));
    const auto x = P.f32(P.core().x), y = P.f32(P.core().y), z = P.f32(P.core().z);
    const auto vx = P.f32(P.core().vx);
    double most = 0, ahead = 0;
    int n = 0;
    const double front = 0.16 + 0.2 * t;
    for (std::size_t i = 0; i < P.size(); ++i) {
      most = std::max(most, rho[i] / (m[i] * delta0) - 1.0);
      if (x[i] > front && x[i] < front + 0.03 && std::abs(y[i] - 0.15) < 0.03 && std::abs(z[i] - 0.15) < 0.03) {
        ahead += vx[i];
        ++n;
      }
    }
    std::printf("moving box at %.1f s: largest density error %.2e, the air ahead at %.3f m/s\n", t, most,
                ahead / std::max(n, 1));
    EXPECT_LT(most, 5e-3) << "at " << t << " s";
    ASSERT_GT(n, 0);
    EXPECT_GT(ahead / n, 0.1) << "the air ahead of a face moving at 0.2 m/s, at " << t << " s";
  }
}

TEST(Air, SmokeAtTheEndOfItsLifetimeBecomesAir) {
  Json j = closed_box();
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "burst", "temperature": 293.15, "lifetime": 0.05,
      "shape": {"type": "box", "center": [0.15, 0.15, 0.15], "size": [0.1, 0.1, 0.1]}}])");
  j["compositions"]["smoke"]["aerosol"] = {{"loading", 0.005}};
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  ASSERT_FALSE(w.step(0.002));
  const std::size_t total = w.particles().size();
  ASSERT_GT(count_of(w.particles(), composition_index(s, "smoke")), 0u);
  ASSERT_FALSE(w.advance_to(0.1));
  EXPECT_EQ(count_of(w.particles(), composition_index(s, "smoke")), 0u);
  // It stays as air: the volume it filled is not left empty.
  EXPECT_EQ(w.particles().size(), total);
  // Its aerosol is dropped (counted as retired); what had mixed into the air
  // around it before stays airborne, and none is lost.
  const AerosolBalance a = w.aerosol_balance();
  EXPECT_GT(a.retired, 0.5 * a.emitted);
  EXPECT_NEAR(a.airborne + a.retired, a.emitted, 1e-4 * a.emitted);
}

TEST(Air, WindFromAnInflowFaceCrossesTheDomainWithItsMassKept) {
  Json j = closed_box();
  j["domain"]["max"] = {0.6, 0.2, 0.2};
  j["domain"]["faces"] = Json::parse(R"({"x_min": {"type": "inflow", "velocity": [0.5, 0, 0]}, "x_max": "outflow"})");
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  uint32_t first_new = 0;
  std::size_t inside0 = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    first_new = std::max(first_new, w.particles().u32(w.particles().core().id)[i] + 1);
    const float x0 = w.particles().f32(w.particles().core().x)[i];
    inside0 += x0 >= 0 && x0 <= 0.6f ? 1 : 0;
  }
  ASSERT_FALSE(w.advance_to(1.5));  // the wind crosses the domain 1.25 times
  const Particles& P = w.particles();
  const auto x = P.f32(P.core().x), vx = P.f32(P.core().vx);
  const auto id = P.u32(P.core().id);
  double v_in = 0;
  std::size_t n_in = 0, inside = 0, original = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (x[i] < 0 || x[i] > 0.6f) continue;
    ++inside;
    original += id[i] < first_new ? 1 : 0;
    if (x[i] < 0.1f) v_in += vx[i], ++n_in;
  }
  v_in /= static_cast<double>(std::max<std::size_t>(n_in, 1));
  std::printf("after 1.5 s: %zu particles inside, %zu of them there at the start; vx by the inflow %.3f m/s\n",
              inside, original, v_in);
  EXPECT_NEAR(v_in, 0.5, 0.05);
  // As much enters as leaves: the domain neither empties nor packs.
  EXPECT_NEAR(static_cast<double>(inside), static_cast<double>(inside0), 0.03 * static_cast<double>(inside0));
  // The air that filled the domain has been blown out through the far face.
  EXPECT_LT(original, inside / 4);
}

TEST(Air, StatsCountTheAirApartFromTheSmoke) {
  Json j = closed_box();
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "burst", "temperature": 400, "lifetime": 100,
      "shape": {"type": "sphere", "center": [0.15, 0.1, 0.15], "radius": 0.05}}])");
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  ASSERT_FALSE(w.advance_to(0.1));
  const FrameStats st = measure(w.particles(), s);
  const Json line = Json::parse(stats_json_line(st));
  ASSERT_TRUE(line.contains("air")) << line.dump();
  EXPECT_EQ(line["air"]["particles"].get<std::size_t>(), count_of(w.particles(), s.air_composition()));
  EXPECT_GT(line["air"]["kinetic_energy"].get<double>(), 0.0);
  // The centroid is the smoke's, not the box's middle.
  EXPECT_LT(line["centroid"][1].get<double>(), 0.14);
}

// Previews draw the aerosol, not the medium: air carrying mixed-in traces
// looks like clear air, and air that took up real smoke shows.
TEST(Air, PreviewsDrawTheAerosolNotTheAir) {
  Json j = closed_box();
  j["compositions"]["smoke"]["aerosol"] = {{"loading", 0.005}};
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  Particles P = w.particles();
  const AttrId a = P.find("aerosol_smoke");
  ASSERT_LT(a, P.attributes().size());
  const PreviewRange range = preview_range(s);
  auto largest_difference = [](const Image& x, const Image& y) {
    float d = 0;
    for (std::size_t i = 0; i < x.rgb.size(); ++i) d = std::max(d, std::abs(x.rgb[i] - y.rgb[i]));
    return d;
  };
  for (float& x : P.f32(a)) x = 0;
  const Image clear = render_preview(P, s, range);
  auto take_up_smoke = [&] {  // a hundred particles have taken up smoke
    for (std::size_t i = 0; i < 100; ++i) P.f32(a)[i] = 0.005f;
  };
  for (float& x : P.f32(a)) x = 1e-9f;
  take_up_smoke();
  const Image traces = render_preview(P, s, range);
  for (float& x : P.f32(a)) x = 0;
  take_up_smoke();
  const Image smoke = render_preview(P, s, range);
  const float shows = largest_difference(smoke, clear), haze = largest_difference(traces, smoke);
  std::printf("preview: smoke against clear air %.4f, traces everywhere against none %.2e\n", shows, haze);
  EXPECT_GT(shows, 0.005f);
  EXPECT_LT(haze, 1e-3f * shows);
}

// A sphere of gas lighter than the air, released from rest: the air around
// it must be pushed aside, so it starts up at g (rho_a - rho_p) / (rho_p +
// C_a rho_a) with C_a = 0.5, well below smoke-only mode's g (rho_a / rho_p - 1).
double initial_rise_acceleration(bool air) {
  Json j = closed_box();
  j["domain"]["max"] = {0.4, 0.6, 0.4};
  j["ambient"]["air"] = air;
  if (!air) j["solver"]["drag"] = 0;
  const double t_light = 293.15 * 1.3;  // 30 % lighter at the same pressure
  j["emitters"] = Json::parse(R"([{"composition": "smoke", "mode": "burst", "lifetime": 100,
      "shape": {"type": "sphere", "center": [0.2, 0.25, 0.2], "radius": 0.07}}])");
  j["emitters"][0]["temperature"] = t_light;
  const SceneDef s = scene_from(j.dump());
  World w(test::compiled(s));
  const int smoke = composition_index(s, "smoke");
  auto mean_vy = [&] {
    const Particles& P = w.particles();
    const auto comp = P.u8(P.core().composition);
    const auto vy = P.f32(P.core().vy);
    double v = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (comp[i] != smoke) continue;
      v += vy[i];
      ++n;
    }
    return v / static_cast<double>(std::max<std::size_t>(n, 1));
  };
  EXPECT_FALSE(w.advance_to(0.05));
  return mean_vy() / 0.05;
}

TEST(Air, ALightParcelAcceleratesWithTheAirsAddedMass) {
  const double g = 9.81, ratio = 1.0 / 1.3;  // rho_p / rho_a
  const double expected = g * (1 - ratio) / (ratio + 0.5);
  const double with_air = initial_rise_acceleration(true);
  const double smoke_only = initial_rise_acceleration(false);
  std::printf("initial acceleration: air mode %.2f, smoke only %.2f, theory with added mass %.2f m/s^2\n", with_air,
              smoke_only, expected);
  EXPECT_NEAR(smoke_only, g * (1 / ratio - 1), 0.1 * g * (1 / ratio - 1));
  EXPECT_NEAR(with_air, expected, 0.15 * expected);
}

}  // namespace
}  // namespace wisp
