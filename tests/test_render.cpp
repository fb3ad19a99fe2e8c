// The volume renderer: analytic answers (a slab's transmittance and its
// single scattering), what an empty frame, a blob of smoke and a collider
// look like from a known camera, thread-count independence, and `wisp render`
// end to end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "render/lighting.h"
#include "support.h"
#include "wisp/frames.h"
#include "wisp/geometry.h"
#include "wisp/render.h"
#include "wisp/volume.h"
#include "wisp/world.h"

namespace wisp {
namespace {

namespace fs = std::filesystem;

// A render with nothing but the background: no light, no sky, no ground.
RenderDef dark_render(int w, int h, Vec3 background) {
  RenderDef r;
  r.width = w;
  r.height = h;
  r.light_intensity = 0;
  r.sky_intensity = 0;
  r.ground = false;
  r.background = background;
  return r;
}

SceneGeometry no_colliders() { return SceneGeometry(*test::compiled(SceneDef{})); }

// A slab of uniform extinction sigma (1/m) `layers` voxels thick along z,
// wide in x and y, scattering `albedo` of what it removes, white.
VolumeGrid slab(float sigma, int layers, float albedo, float voxel = 0.05f) {
  VolumeGrid g;
  g.origin = {0, 0, 0};
  g.voxel = voxel;
  g.nx = g.ny = 24;
  g.nz = layers;
  g.extinction.assign(g.size(), sigma);
  g.density.assign(g.size(), 1.0f);
  for (auto* f : {&g.scatter_r, &g.scatter_g, &g.scatter_b}) f->assign(g.size(), sigma * albedo);
  return g;
}

// Looking along -z at the slab's middle from 8 m in front, a narrow view
// that stays inside its width.
CameraDef head_on(const VolumeGrid& g) {
  const float cx = g.origin.x + 0.5f * static_cast<float>(g.nx - 1) * g.voxel;
  const float cy = g.origin.y + 0.5f * static_cast<float>(g.ny - 1) * g.voxel;
  CameraDef c;
  c.set = true;
  c.position = {cx, cy, 10};
  c.target = {cx, cy, 0};
  c.fov = 3;
  return c;
}

// The optical depth of the slab along a ray through it: the trilinear field
// falls to zero one voxel outside the outer voxel centres, ramping linearly,
// so the slab is `layers` voxels thick to the ray.
float slab_tau(const VolumeGrid& g, Vec3 d) {
  return g.extinction[0] * static_cast<float>(g.nz) * g.voxel / std::abs(d.z);
}

// ---------------------------------------------------------------------------
// Analytic answers

TEST(RenderFurnace, AbsorbingSlabTransmitsBackgroundTimesExpMinusTau) {
  const SceneGeometry geo = no_colliders();
  SceneDef scene;
  const Vec3 B{0.5f, 0.6f, 0.7f};
  float worst = 0;  // the largest relative error seen, printed for docs/validation.md
  for (const float tau : {0.5f, 1.0f, 2.0f}) {
    const int layers = 40;
    const VolumeGrid g = slab(tau / (layers * 0.05f), layers, 0.0f);
    RenderDef r = dark_render(32, 24, B);
    r.camera = head_on(g);
    const Image img = render_volume(g, geo, scene, r, 2);
    const Camera cam = resolve_camera(r.camera, scene.domain, r.width, r.height);
    for (int y = 0; y < r.height; ++y) {
      for (int x = 0; x < r.width; ++x) {
        const Vec3 d = cam.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const float T = std::exp(-slab_tau(g, d));
        const Vec3 L = img.at(x, y);
        worst = std::max(worst, std::abs(L.x / (B.x * T) - 1));
        ASSERT_NEAR(L.x, B.x * T, 0.01f * B.x * T) << "tau " << tau << " pixel " << x << "," << y;
        ASSERT_NEAR(L.y, B.y * T, 0.01f * B.y * T);
        ASSERT_NEAR(L.z, B.z * T, 0.01f * B.z * T);
      }
    }
  }
  std::printf("slab transmittance: largest relative error %.2e (tau 0.5, 1, 2)\n", static_cast<double>(worst));
}

TEST(RenderFurnace, ScatteringSlabAddsTheSingleScatteredLight) {
  // Albedo 1 lit from the side with no shadowing: every sample sees the
  // full light, so L = B exp(-tau) + E gain p(cos) / (4 pi) (1 - exp(-tau)).
  const SceneGeometry geo = no_colliders();
  SceneDef scene;
  const Vec3 B{0.2f, 0.2f, 0.2f};
  const float tau = 1.0f;
  const int layers = 40;
  const VolumeGrid g = slab(tau / (layers * 0.05f), layers, 1.0f);
  RenderDef r = dark_render(32, 24, B);
  r.camera = head_on(g);
  r.light_intensity = 2.0f;
  r.light_color = {1, 1, 1};
  r.light_direction = {1, 0, 0};
  r.shadows = false;
  const Image img = render_volume(g, geo, scene, r, 2);
  const Camera cam = resolve_camera(r.camera, scene.domain, r.width, r.height);
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const Vec3 d = cam.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const float T = std::exp(-slab_tau(g, d));
      const float p = render::phase_hg(dot(Vec3{1, 0, 0}, -d));
      const float expected = B.x * T + 2.0f * render::kScatterGain / (4 * render::kPi) * p * (1 - T);
      ASSERT_NEAR(img.at(x, y).x, expected, 0.01f * expected) << x << "," << y;
    }
  }
}

TEST(RenderFurnace, PhaseFunctionHasMeanOneAndLeansForward) {
  // The mean over the sphere of a function of cos theta is half its integral over [-1, 1].
  double sum = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const float c = -1.0f + 2.0f * (static_cast<float>(i) + 0.5f) / n;
    sum += render::phase_hg(c);
  }
  EXPECT_NEAR(sum / n, 1.0, 1e-3);
  EXPECT_GT(render::phase_hg(1), render::phase_hg(-1));
}

TEST(RenderFurnace, PointLightFallsOffAsInverseSquare) {
  RenderDef r;
  r.light = LightType::point;
  r.light_position = {0, 3, 0};
  r.light_color = {1, 1, 1};
  r.light_intensity = 2;
  const render::Light light = render::make_light(r);
  Vec3 l, e1, e2;
  float d1, d2;
  light.toward({0, 2, 0}, l, d1, e1);
  EXPECT_NEAR(d1, 1.0f, 1e-6f);
  EXPECT_NEAR(l.y, 1.0f, 1e-6f);
  EXPECT_NEAR(e1.x, 2.0f, 1e-5f) << "the intensity is the light at 1 m";
  light.toward({0, 1, 0}, l, d2, e2);
  EXPECT_NEAR(e2.x, e1.x / 4, 1e-5f);
}

TEST(RenderSettings, BadValuesNameTheirKey) {
  RenderDef r;
  EXPECT_FALSE(validate_render(r)) << "the defaults are valid";
  r.step = 0;
  auto e = validate_render(r);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->where, "output.render.step");
  r = RenderDef{};
  r.camera.set = true;  // position == target
  e = validate_render(r);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->where, "output.render.camera");
  r = RenderDef{};
  r.video = "avi";
  e = validate_render(r);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->where, "output.render.video");
}

// ---------------------------------------------------------------------------
// Pictures of known scenes

TEST(RenderImage, EmptyFrameIsTheBackgroundEverywhere) {
  SceneDef scene = test::scene_from(R"({"solver": {"particle_spacing": 0.05}})");
  SceneGeometry geo(*test::compiled(scene));
  RenderDef r;
  r.width = 40;
  r.height = 30;
  r.ground = false;
  const Particles none;
  const Image img = render_particles(none, geo, scene, r, 0.0, 2);
  Image bg{1, 1, {r.background.x, r.background.y, r.background.z}};
  const std::vector<uint8_t> want = to_srgb8(bg);
  auto png = decode_png(encode_png(img));
  ASSERT_TRUE(png) << png.error().text();
  ASSERT_EQ(png->width, 40);
  ASSERT_EQ(png->height, 30);
  for (std::size_t i = 0; i < png->rgb.size(); i += 3) {
    ASSERT_EQ(png->rgb[i], want[0]) << "pixel " << i / 3;
    ASSERT_EQ(png->rgb[i + 1], want[1]);
    ASSERT_EQ(png->rgb[i + 2], want[2]);
  }
}

// A ball of dense smoke (a burst: a lattice in a sphere) at `center`.
std::string blob_scene(Vec3 center, float radius, const std::string& colliders) {
  std::ostringstream s;
  s << R"({"domain": {"min": [-1, 0, -1], "max": [1, 2, 1]},
    "solver": {"particle_spacing": 0.04},
    "compositions": {"smoke": {"aerosol": {"loading": 0.01}}},
    "emitters": [{"composition": "smoke", "mode": "burst",
                  "shape": {"type": "sphere", "center": [)"
    << center.x << "," << center.y << "," << center.z << R"(], "radius": )" << radius << R"(}}],
    "colliders": [)" << colliders << R"(],
    "output": {"frames": 1}})";
  return s.str();
}

TEST(RenderImage, SmokeShowsWhereItsParticlesProjectAndNowhereFarFromThem) {
  const Vec3 center{0.2f, 1.0f, -0.1f};
  const float radius = 0.2f;
  SceneDef scene = test::scene_from(blob_scene(center, radius, ""));
  World world(test::compiled(scene));
  const Particles& P = world.particles();
  ASSERT_GT(P.size(), 100u);
  SceneGeometry geo(*test::compiled(scene));
  RenderDef r;
  r.width = 80;
  r.height = 60;
  r.ground = false;
  r.camera.set = true;
  r.camera.position = {0.5f, 1.4f, 3.0f};
  r.camera.target = {0.0f, 1.0f, 0.0f};
  r.camera.fov = 30;
  const Image img = render_particles(P, geo, scene, r, 0.0, 2);
  const Camera cam = resolve_camera(r.camera, scene.domain, r.width, r.height);

  const auto& c = P.core();
  int seen = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    float px, py;
    const Vec3 p{P.f32(c.x)[i], P.f32(c.y)[i], P.f32(c.z)[i]};
    ASSERT_TRUE(cam.project(p, px, py));
    const int x = static_cast<int>(px), y = static_cast<int>(py);
    ASSERT_TRUE(x >= 0 && y >= 0 && x < r.width && y < r.height) << "the blob is in view";
    const Vec3 L = img.at(x, y);
    EXPECT_GT(length(L - r.background), 0.02f) << "particle " << i << " at pixel " << x << "," << y;
    ++seen;
  }
  EXPECT_EQ(seen, static_cast<int>(P.size()));

  // Beyond the kernel's reach around the ball, the rays meet no smoke.
  const float reach = radius + scene.solver.support() + 0.05f;
  int far = 0;
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const Vec3 d = cam.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const Vec3 to_center = center - cam.eye;
      const float miss = length(to_center - d * dot(to_center, d));  // the ray's distance from the centre
      if (miss < reach) continue;
      ++far;
      const Vec3 L = img.at(x, y);
      ASSERT_EQ(L.x, r.background.x) << x << "," << y;
      ASSERT_EQ(L.y, r.background.y);
      ASSERT_EQ(L.z, r.background.z);
    }
  }
  EXPECT_GT(far, r.width * r.height / 2);
}

// A sphere obstacle in front of a wider ball of smoke, the camera level with
// both, the light from above.
struct ColliderScene {
  SceneDef with_smoke = test::scene_from(
      blob_scene({0, 1, -0.5f}, 0.35f, R"({"shape": {"type": "sphere", "center": [0, 1, 0.2], "radius": 0.15}})"));
  RenderDef render;
  ColliderScene() {
    render.width = 96;
    render.height = 72;
    render.camera.set = true;
    render.camera.position = {0, 1, 3};
    render.camera.target = {0, 1, 0};
    render.camera.fov = 40;
    render.light_direction = {0, -1, -0.5f};
  }
  Camera camera() const { return resolve_camera(render.camera, with_smoke.domain, render.width, render.height); }
};

TEST(RenderImage, ColliderIsAShadedSurfaceInFrontOfTheSmokeAndTheGroundShowsBelowTheHorizon) {
  ColliderScene cs;
  World world(test::compiled(cs.with_smoke));
  const Particles& smoke = world.particles();
  const Particles none;
  SceneGeometry geo(*test::compiled(cs.with_smoke));
  const Image with = render_particles(smoke, geo, cs.with_smoke, cs.render, 0.0, 2);
  const Image without = render_particles(none, geo, cs.with_smoke, cs.render, 0.0, 2);
  const Camera cam = cs.camera();
  auto pixel = [&](Vec3 p, int& x, int& y) {
    float px, py;
    ASSERT_TRUE(cam.project(p, px, py));
    x = static_cast<int>(px);
    y = static_cast<int>(py);
  };
  int x, y;
  // The sphere's centre: a surface, the same with the smoke behind it as without.
  pixel({0, 1, 0.2f}, x, y);
  EXPECT_GT(length(without.at(x, y) - cs.render.background), 0.05f) << "the sphere shows";
  EXPECT_NEAR(with.at(x, y).x, without.at(x, y).x, 1e-4f) << "the smoke behind it is hidden";
  // Lit from above: its upper part brighter than its lower.
  int xt, yt, xb, yb;
  pixel({0, 1.11f, 0.3f}, xt, yt);
  pixel({0, 0.89f, 0.3f}, xb, yb);
  EXPECT_GT(without.at(xt, yt).y, 1.5f * without.at(xb, yb).y);
  // Beside the sphere, the smoke.
  pixel({0.28f, 1, -0.5f}, x, y);
  EXPECT_GT(length(with.at(x, y) - without.at(x, y)), 0.02f) << "smoke beside the sphere";
  // The camera is level at 1 m: the top row is sky, the bottom row ground.
  EXPECT_EQ(without.at(2, 0).x, cs.render.background.x);
  EXPECT_GT(length(without.at(2, cs.render.height - 1) - cs.render.background), 0.05f) << "ground below the horizon";
  // The ground receives the smoke's shadow: the light goes down and back
  // (0, -1, -0.5), so the ball's shadow falls about (0, 0, -1).
  pixel({0, 0, -1.0f}, x, y);
  EXPECT_LT(with.at(x, y).y, 0.9f * without.at(x, y).y) << "the smoke's shadow on the ground";
  // And the sphere's shadow, at (0, 0, -0.3), against open ground beside it.
  int xs, ys, xo, yo;
  pixel({0, 0, -0.3f}, xs, ys);
  pixel({0.6f, 0, -0.3f}, xo, yo);
  EXPECT_LT(without.at(xs, ys).y, 0.8f * without.at(xo, yo).y) << "the sphere's shadow on the ground";
}

TEST(RenderImage, SameImageForOneAndTwoThreads) {
  ColliderScene cs;
  World world(test::compiled(cs.with_smoke));
  SplatOptions opt;
  opt.fields = false;
  const VolumeGrid grid = splat(world.particles(), cs.with_smoke, opt);
  SceneGeometry geo(*test::compiled(cs.with_smoke));
  const Image one = render_volume(grid, geo, cs.with_smoke, cs.render, 1);
  const Image two = render_volume(grid, geo, cs.with_smoke, cs.render, 2);
  ASSERT_EQ(one.rgb.size(), two.rgb.size());
  EXPECT_EQ(std::memcmp(one.rgb.data(), two.rgb.data(), one.rgb.size() * sizeof(float)), 0);
}

TEST(RenderImage, ToneMapKeepsColoursBelowTheKneeAndNeverClipsFlat) {
  const Image img{4, 1, {0.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.5f, 2.0f, 2.0f, 2.0f, 8.0f, 8.0f, 8.0f}};
  const auto v = to_srgb8(img);
  EXPECT_EQ(v[0], 0);
  EXPECT_EQ(v[3], 188);  // sRGB of 0.5, untouched by the tone map
  EXPECT_LT(v[6], v[9]);
  EXPECT_LT(v[6], 255);
}

TEST(RenderFrames, EveryNthAndTheLast) {
  const std::vector<int> all = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(select_frames(all, 3, 0, 100), (std::vector<int>{0, 3, 6, 7}));
  EXPECT_EQ(select_frames(all, 1, 2, 4), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(select_frames(all, 4, 5, 7), (std::vector<int>{7}));
  EXPECT_TRUE(select_frames(all, 1, 10, 20).empty());
}

TEST(RenderVideo, WithoutTheEncoderItSaysWhereTheFramesAre) {
  auto v = make_video("/tmp/frames-here", {0, 1}, 30, "gif", "x", "wisp-test-no-such-encoder");
  ASSERT_TRUE(v) << v.error().text();
  EXPECT_TRUE(v->path.empty());
  EXPECT_EQ(v->warning, "wisp-test-no-such-encoder is not installed: the frames are in /tmp/frames-here; install "
                        "wisp-test-no-such-encoder for a video");
}

// ---------------------------------------------------------------------------
// wisp render

using test::lines_of;
using test::shell_word;

void expect_one_error_line(const test::CliResult& r, const std::string& must_contain) {
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
  EXPECT_EQ(lines[0].rfind("wisp: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(must_contain), std::string::npos) << lines[0] << "\nexpected to contain: " << must_contain;
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

// One tiny run shared by the CLI tests: a ball of smoke, frames 0 to 3.
class CliRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest may run these tests side by side.
    dir_ = new fs::path(test::temp_dir("render-cli-" + std::to_string(::getpid())));
    test::write_text(*dir_ / "scene.json", R"({
      "name": "render test",
      "domain": {"min": [-0.5, 0, -0.5], "max": [0.5, 1, 0.5]},
      "solver": {"particle_spacing": 0.05},
      "compositions": {"smoke": {"aerosol": {"loading": 0.01}}},
      "emitters": [{"composition": "smoke", "mode": "burst", "temperature": 400,
                    "shape": {"type": "sphere", "center": [0, 0.4, 0], "radius": 0.15}}],
      "output": {"fps": 30, "frames": 3, "preview_every": 0}})");
    run_ok_ = test::run_cli("run " + shell_word(*dir_ / "scene.json") + " --quiet --out " + shell_word(*dir_ / "run"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  void SetUp() override { ASSERT_EQ(run_ok_.exit_code, 0) << run_ok_.err; }
  static fs::path dir() { return *dir_; }
  static std::string run_dir() { return shell_word(*dir_ / "run"); }

 private:
  static inline fs::path* dir_ = nullptr;
  static inline test::CliResult run_ok_;
};

TEST_F(CliRender, WritesEveryFrameAtTheSizeAsked) {
  const fs::path out = dir() / "r-size";
  const auto r = test::run_cli("render " + run_dir() + " --size 64x48 --out " + shell_word(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int f = 0; f <= 3; ++f) {
    const fs::path png = out / render_file_name(f);
    ASSERT_TRUE(fs::is_regular_file(png)) << png;
    auto img = decode_png(test::read_text(png));
    ASSERT_TRUE(img) << img.error().text();
    EXPECT_EQ(img->width, 64);
    EXPECT_EQ(img->height, 48);
  }
  EXPECT_EQ(lines_of(r.err).size(), 4u) << "a progress line a frame:\n" << r.err;
  EXPECT_NE(r.out.find("per frame"), std::string::npos) << r.out;
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "a temporary file left: " << e.path();
  }
}

TEST_F(CliRender, DefaultOutIsTheRunsRenderFolderAndEveryPicksFrames) {
  const auto r = test::run_cli("render " + run_dir() + " --size 32x24 --every 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir() / "run" / "render";
  EXPECT_TRUE(fs::is_regular_file(out / render_file_name(0)));
  EXPECT_FALSE(fs::exists(out / render_file_name(1)));
  EXPECT_TRUE(fs::is_regular_file(out / render_file_name(2)));
  EXPECT_TRUE(fs::is_regular_file(out / render_file_name(3))) << "the last frame always";
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(CliRender, FramesRangeRendersOnlyThose) {
  const fs::path out = dir() / "r-range";
  const auto r = test::run_cli("render " + run_dir() + " --size 32x24 --frames 1:2 --out " + shell_word(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / render_file_name(0)));
  EXPECT_TRUE(fs::exists(out / render_file_name(1)));
  EXPECT_TRUE(fs::exists(out / render_file_name(2)));
  EXPECT_FALSE(fs::exists(out / render_file_name(3)));
}

TEST_F(CliRender, BadArgumentsNameTheFlag) {
  const fs::path out = dir() / "r-bad";
  for (const auto& [args, flag] : std::vector<std::pair<std::string, std::string>>{
           {"--size 64by48", "--size"},
           {"--size 0x48", "--size"},
           {"--camera 1,2:3", "--camera"},
           {"--camera 0,1,3:0,1,3", "--camera"},
           {"--camera 0,1,3:0,1,0:200", "--camera"},
           {"--every 0", "--every"},
           {"--frames 5:2", "--frames"},
           {"--frames 9:12", "--frames"},
           {"--video avi", "--video"},
           {"--light 1,2", "--light"}}) {
    const auto r = test::run_cli("render " + run_dir() + " " + args + " --out " + shell_word(out));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    expect_one_error_line(r, flag);
  }
  EXPECT_FALSE(fs::exists(out / render_file_name(0))) << "nothing rendered on bad arguments";
}

TEST_F(CliRender, NotARunFolderIsInvalid) {
  const fs::path empty = dir() / "not-a-run";
  fs::create_directories(empty);
  const auto r = test::run_cli("render " + shell_word(empty));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_one_error_line(r, "not-a-run");
}

TEST_F(CliRender, UnwritableOutputIsAnIoError) {
  const fs::path file = dir() / "a-file";
  test::write_text(file, "x");
  const auto r = test::run_cli("render " + run_dir() + " --size 16x12 --out " + shell_word(file / "sub"));
  EXPECT_EQ(r.exit_code, 4) << r.err;
  expect_one_error_line(r, "a-file");
}

TEST_F(CliRender, GifVideo) {
  const fs::path out = dir() / "r-gif";
  // The project's install script installs it; without it see the test below.
  ASSERT_TRUE(on_path("ffmpeg")) << "ffmpeg is not on PATH (bash scripts/install-deps.sh installs it)";
  const auto r = test::run_cli("render " + run_dir() + " --size 32x24 --video gif --out " + shell_word(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path gif = out / "render-test.gif";
  ASSERT_TRUE(fs::is_regular_file(gif)) << r.out;
  EXPECT_EQ(test::read_text(gif).substr(0, 4), "GIF8");
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().filename() == ".wisp-lock") continue;  // the folder's lock, kept on purpose
    EXPECT_EQ(e.path().filename().string().rfind('.', 0), std::string::npos) << "scratch left: " << e.path();
  }
}

// output.render.enabled: wisp run renders every Nth frame and the last as
// it writes them, and the video of them at the end.
TEST(RunRender, RunRendersTheFramesItsSceneAsks) {
  ASSERT_TRUE(on_path("ffmpeg")) << "ffmpeg is not on PATH (bash scripts/install-deps.sh installs it)";
  const auto dir = test::temp_dir("render-run-" + std::to_string(::getpid()));
  test::write_text(dir / "scene.json", R"({
    "name": "render during run",
    "domain": {"min": [-0.5, 0, -0.5], "max": [0.5, 1, 0.5]},
    "solver": {"particle_spacing": 0.05},
    "compositions": {"smoke": {"aerosol": {"loading": 0.01}}},
    "emitters": [{"composition": "smoke", "mode": "burst", "temperature": 400,
                  "shape": {"type": "sphere", "center": [0, 0.4, 0], "radius": 0.15}}],
    "output": {"fps": 30, "frames": 5, "preview_every": 0,
               "render": {"enabled": true, "every": 2, "size": [40, 30], "video": "gif"}}})");
  auto r = test::run_cli("run " + shell_word(dir / "scene.json") + " --quiet --out " + shell_word(dir / "run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "run" / "render")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"frame_00000.png", "frame_00002.png", "frame_00004.png",
                                             "frame_00005.png", "render-during-run.gif"}));
  auto img = decode_png(test::read_text(dir / "run" / "render" / "frame_00004.png"));
  ASSERT_TRUE(img) << img.error().text();
  EXPECT_EQ(img->width, 40);
  // The same frame rendered afterwards from the run's files is the same picture.
  r = test::run_cli("render " + shell_word(dir / "run") + " --frames 4 --quiet --out " + shell_word(dir / "again"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_text(dir / "again" / "frame_00004.png"), test::read_text(dir / "run" / "render" / "frame_00004.png"));
  fs::remove_all(dir);
}

TEST_F(CliRender, WithoutFfmpegTheFramesStayAndItWarns) {
  const fs::path out = dir() / "r-noffmpeg";
  // The command alone, found by its full path, with a PATH that has no ffmpeg.
  const std::string cmd = "PATH=/nonexistent " + std::string(wisp::test::cli_path()) + " render " + run_dir() +
                          " --size 16x12 --video mp4 --quiet --out " + shell_word(out) + " 2>" +
                          shell_word(dir() / "noffmpeg.err") + " >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const std::string err = test::read_text(dir() / "noffmpeg.err");
  EXPECT_NE(err.find("wisp: warning: ffmpeg is not installed: the frames are in"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_regular_file(out / render_file_name(3)));
  EXPECT_FALSE(fs::exists(out / "render-test.mp4"));
}

}  // namespace
}  // namespace wisp
