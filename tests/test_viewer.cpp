// wisp view, headless: the viewer draws into a virtual X display, saves a
// picture of its window, and the test checks that the smoke is where its
// particles project (with the viewer's own camera maths), that empty sky is
// the background colour, and that the panel was drawn. Also the camera maths
// on its own, playback of a finished run, and the error paths.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "support.h"
#include "viewer/camera.h"
#include "viewer/layout.h"
#include "wisp/render.h"
#ifdef WISP_HAS_VIEWER
#include "viewer/depth_sort.h"
#include "viewer/particle_colors.h"
#include "viewer/settings.h"
#include "viewer/sim_thread.h"
#include "viewer/snapshot.h"
#include "wisp/geometry.h"
#endif

namespace wisp {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// The camera maths, without a window

TEST(ViewerCamera, TheTargetProjectsToTheMiddleOfTheView) {
  const viewer::Viewport vp{380, 0, 580, 640};
  const auto cam = viewer::camera_looking({1, 2, 3}, {0.5f, 0.2f, -1}, 2.0f);
  float x = 0, y = 0;
  ASSERT_TRUE(viewer::project(cam.view_projection(vp.aspect()), vp, cam.target, x, y));
  EXPECT_NEAR(x, 380 + 290, 1e-3);
  EXPECT_NEAR(y, 320, 1e-3);
  // The eye it was given back, from its yaw, pitch and distance.
  EXPECT_NEAR(cam.eye().x, 1, 1e-5);
  EXPECT_NEAR(cam.eye().y, 2, 1e-5);
  EXPECT_NEAR(cam.eye().z, 3, 1e-5);
}

TEST(ViewerCamera, UpIsUpAndRightIsRightOnScreen) {
  const viewer::Viewport vp{0, 0, 800, 600};
  const auto vpm = viewer::camera_looking({0, 0, 5}, {0, 0, 0}, 1.0f).view_projection(vp.aspect());
  float x = 0, y = 0;
  ASSERT_TRUE(viewer::project(vpm, vp, {0, 1, 0}, x, y));
  EXPECT_LT(y, 300);  // image rows count down
  EXPECT_NEAR(x, 400, 1e-3);
  ASSERT_TRUE(viewer::project(vpm, vp, {1, 0, 0}, x, y));
  EXPECT_GT(x, 400);
  // Behind the camera: nowhere on screen.
  EXPECT_FALSE(viewer::project(vpm, vp, {0, 0, 6}, x, y));
}

TEST(ViewerCamera, FramingABoxKeepsAllOfItInView) {
  const viewer::Viewport vp{0, 0, 400, 900};  // narrow: the horizontal field of view decides
  auto cam = viewer::camera_looking({3, 1, 2}, {0, 0, 0}, 5.0f);
  const Vec3 lo{-1, 0, -2}, hi{2, 3, 0.5f};
  viewer::frame_box(cam, lo, hi, vp.aspect());
  const auto vpm = cam.view_projection(vp.aspect());
  for (int k = 0; k < 8; ++k) {
    const Vec3 c{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
    float x = 0, y = 0;
    ASSERT_TRUE(viewer::project(vpm, vp, c, x, y)) << "corner " << k;
    EXPECT_GE(x, 0);
    EXPECT_LE(x, 400);
    EXPECT_GE(y, 0);
    EXPECT_LE(y, 900);
  }
}

TEST(ViewerCamera, OrbitKeepsTheDistanceAndPanMovesTheTarget) {
  auto cam = viewer::camera_looking({0, 0, 4}, {0, 0, 0}, 1.0f);
  cam.orbit(120, -40);
  EXPECT_NEAR(length(cam.eye() - cam.target), 4, 1e-4);
  cam.orbit(0, 1e6f);  // never over the top, where "up" flips
  EXPECT_LE(cam.pitch, viewer::kMaxPitch);
  const Vec3 before = cam.target;
  cam.pan(10, 0, 600);
  EXPECT_GT(length(cam.target - before), 0);
  cam.zoom(1);
  EXPECT_NEAR(cam.distance, 3.6f, 1e-4);
}

#ifdef WISP_HAS_VIEWER

using test::shell_word;
using viewer::kBackground;

using test::run_shell;

// A fresh folder for one test (one per process: tests may run side by
// side), removed when the test ends.
struct TempDir {
  explicit TempDir(const std::string& name) : path(test::temp_dir(name + std::to_string(::getpid()))) {}
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  fs::path path;
};

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// The viewer under a virtual display. Each process asks for its own server
// number first, so that tests running side by side do not race for one.
test::CliResult run_view(const std::string& args) {
  const int server = 100 + static_cast<int>(::getpid() % 800);
  return run_shell("xvfb-run -a -n " + std::to_string(server) + " -s '-screen 0 1280x800x24' " + std::string(wisp::test::cli_path()) + " view " +
                   args);
}

#define REQUIRE_XVFB()                                                                                       \
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is not installed: the viewer's tests draw into a virtual X display " \
                              "(install the xvfb and xauth packages; scripts/install-deps.sh does)"

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
  }
  bool is_background(int x, int y) const {
    const uint8_t* p = at(x, y);
    return p[0] == kBackground.r && p[1] == kBackground.g && p[2] == kBackground.b;
  }
};

// The viewer's PNG as RGB bytes.
bool read_png(const fs::path& path, Image& img) {
  auto decoded = decode_png(test::read_text(path));
  if (!decoded) {
    ADD_FAILURE() << path << ": " << decoded.error().text();
    return false;
  }
  img.width = decoded->width;
  img.height = decoded->height;
  img.rgb = std::move(decoded->rgb);
  return true;
}

// A ball of smoke at rest in still, weightless air at ambient temperature,
// so that it stays where it was emitted; `velocity` sends it off as a whole.
std::string blob_scene(float vx) {
  std::ostringstream s;
  s << R"({
  "name": "viewer blob",
  "domain": {"min": [-2, -2, -2], "max": [2, 2, 2], "boundary": "open"},
  "ambient": {"temperature": 293.15, "gravity": [0, 0, 0], "wind": [0, 0, 0]},
  "solver": {"particle_spacing": 0.02, "drag": 0.0, "vorticity_confinement": 0.0, "turbulence": {"amplitude": 0.0}},
  "emitters": [
    {"mode": "burst", "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 0.15},
     "velocity": [)" << vx << R"(, 0, 0], "temperature": 293.15, "lifetime": 100}
  ],
  "output": {"fps": 30, "frames": 3, "preview_every": 0}
})";
  return s.str();
}

// The simulation gets one thread in these tests: the software rasteriser and
// the virtual display need the machine's other cores.
constexpr float kBlobRadius = 0.15f;  // m
constexpr int kWidth = 960, kHeight = 640;
const char* const kCamera = "--camera 0,0,1:0,0,0";
const Vec3 kEye{0, 0, 1}, kTarget{0, 0, 0};

// The view-projection and viewport the viewer uses for kCamera in a
// kWidth x kHeight window.
struct Projection {
  viewer::Mat4 view_projection;
  viewer::Viewport viewport;
  bool pixel(Vec3 p, int& x, int& y) const {
    float px = 0, py = 0;
    if (!viewer::project(view_projection, viewport, p, px, py)) return false;
    x = static_cast<int>(px);
    y = static_cast<int>(py);
    return true;
  }
};

Projection blob_projection() {
  Projection p;
  p.viewport = viewer::scene_viewport(kWidth, kHeight, 1.0f);
  // The scene's domain is [-2, 2]^3: its half diagonal sets the far plane.
  const auto cam = viewer::camera_looking(kEye, kTarget, 0.5f * length(Vec3{4, 4, 4}));
  p.view_projection = cam.view_projection(p.viewport.aspect());
  return p;
}

// Of the pixels within `radius` (m) of `center`, seen face on, the fraction
// that is not background.
double smoke_fraction(const Image& img, const Projection& proj, Vec3 center, float radius) {
  int covered = 0, total = 0;
  for (int j = -10; j <= 10; ++j) {
    for (int i = -10; i <= 10; ++i) {
      const Vec3 p = center + Vec3{radius * static_cast<float>(i) / 10, radius * static_cast<float>(j) / 10, 0};
      if (length(p - center) > radius) continue;
      int x = 0, y = 0;
      if (!proj.pixel(p, x, y) || x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      ++total;
      if (!img.is_background(x, y)) ++covered;
    }
  }
  return total > 0 ? static_cast<double>(covered) / total : 0.0;
}

// The fraction of a rectangle's pixels that are background.
double background_fraction(const Image& img, int x0, int y0, int x1, int y1) {
  int bg = 0, total = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      ++total;
      if (img.is_background(x, y)) ++bg;
    }
  }
  return total > 0 ? static_cast<double>(bg) / total : 0.0;
}

// ---------------------------------------------------------------------------
// Headless pictures

TEST(Viewer, LiveScreenshotShowsTheSmokeWhereItsParticlesAre) {
  REQUIRE_XVFB();
  const TempDir scratch("viewer-live-");
  const fs::path& dir = scratch.path;
  test::write_text(dir / "blob.json", blob_scene(0));
  const fs::path png = dir / "shot.png";
  const auto r = run_view(shell_word(dir / "blob.json") + " --size 960x640 --frames 2 --color temperature " + kCamera +
                          " --threads 1 --screenshot " + shell_word(png));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("frame 2"), std::string::npos) << r.out;
  Image img;
  ASSERT_TRUE(read_png(png, img)) << png;
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);
  const Projection proj = blob_projection();

  // (1) The ball's disc, seen face on, is smoke throughout.
  EXPECT_GT(smoke_fraction(img, proj, {0, 0, 0}, 0.8f * kBlobRadius), 0.98);
  int cx = 0, cy = 0;
  ASSERT_TRUE(proj.pixel({0, 0, 0}, cx, cy));
  EXPECT_FALSE(img.is_background(cx, cy)) << "the ball's centre at " << cx << "," << cy;

  // (2) Sky well clear of the ball (its sprites reach 0.165 m out) is background.
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  ASSERT_TRUE(proj.pixel({0.25f, 0.2f, 0}, x0, y0));
  ASSERT_TRUE(proj.pixel({0.3f, -0.2f, 0}, x1, y1));
  ASSERT_LT(x1, kWidth);
  EXPECT_EQ(background_fraction(img, x0, y0, x1, y1), 1.0) << x0 << "," << y0 << " to " << x1 << "," << y1;
  EXPECT_EQ(background_fraction(img, proj.viewport.x + 10, 10, proj.viewport.x + 60, 60), 1.0);

  // (3) The panel was drawn over the left of the window.
  EXPECT_LT(background_fraction(img, 0, 0, viewer::kPanelWidth, kHeight), 0.2);
}

// The window driven as a user drives it: keys and a mouse drag sent through
// the X server to the viewer, each checked by a screenshot (P) taken after it.
TEST(Viewer, KeysAndMouseDoWhatThePanelSays) {
  REQUIRE_XVFB();
  ASSERT_EQ(std::system("command -v xdotool >/dev/null 2>&1"), 0)
      << "xdotool is not installed: this test sends keys and mouse drags to the window "
         "(scripts/install-deps.sh installs it)";
  const TempDir scratch("viewer-keys-");
  const fs::path& dir = scratch.path;
  test::write_text(dir / "blob.json", blob_scene(0.3f));
  // Each action, then P, then a wait until its screenshot is on disk (written
  // whole, under its name only once done), not a fixed time: a loaded
  // machine draws late. The viewer is then closed as a window manager would
  // close it.
  test::write_text(dir / "drive.sh", std::string(R"(#!/bin/sh
cd ")") + dir.string() + R"(" || exit 9
")" + std::string(wisp::test::cli_path()) + R"(" view blob.json --paused --threads 1 --size 800x600 &
pid=$!
w=$(xdotool search --sync --name "wisp" | head -1)
xdotool windowfocus "$w"
sleep 2
n=0
shot() {
  xdotool key --window "$w" p
  f=$(printf 'wisp_screenshot_%03d.png' $n); t=0
  while [ ! -f "$f" ] && [ $t -lt 300 ]; do sleep 0.1; t=$((t + 1)); done
  n=$((n + 1))
}
shot
xdotool mousemove --window "$w" 600 300 mousedown 1 mousemove --window "$w" 640 330 mouseup 1; sleep 1; shot
xdotool key --window "$w" space; sleep 2; xdotool key --window "$w" space; sleep 0.5; shot
xdotool mousemove --window "$w" 600 300 click --repeat 4 --delay 100 5; sleep 0.5; shot
xdotool key --window "$w" f; sleep 0.5; shot
xdotool key --window "$w" r; sleep 1; shot
kill $pid
wait $pid
exit 0
)");
  const int server = 100 + static_cast<int>((::getpid() + 400) % 800);
  const auto r = run_shell("xvfb-run -a -n " + std::to_string(server) + " -s '-screen 0 1280x800x24' sh " +
                           shell_word(dir / "drive.sh"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  std::vector<Image> shots(6);
  for (int k = 0; k < 6; ++k) {
    const fs::path png = dir / fmt::format("wisp_screenshot_{:03d}.png", k);
    ASSERT_TRUE(fs::exists(png)) << "P did not save " << png << "\n" << r.err;
    ASSERT_TRUE(read_png(png, shots[k]));
  }
  // Whether two screenshots differ in the 3D view (right of the panel).
  auto view_differs = [](const Image& a, const Image& b) {
    for (int y = 0; y < a.height; ++y) {
      for (int x = viewer::kPanelWidth + 8; x < a.width; ++x) {
        if (std::memcmp(a.at(x, y), b.at(x, y), 3) != 0) return true;
      }
    }
    return false;
  };
  EXPECT_TRUE(view_differs(shots[0], shots[1])) << "the left drag did not turn the view";
  EXPECT_TRUE(view_differs(shots[1], shots[2])) << "space (play, then pause) did not move the smoke";
  // The wheel moves the camera off the smoke first, so that F has a view to
  // change however far the smoke moved while it played: on a loaded machine
  // it hardly moved, F framed it as it was framed at the start, and the
  // screenshots matched.
  EXPECT_TRUE(view_differs(shots[2], shots[3])) << "the wheel did not zoom";
  EXPECT_TRUE(view_differs(shots[3], shots[4])) << "F did not frame the smoke";
  EXPECT_TRUE(view_differs(shots[4], shots[5])) << "R did not put the smoke back where it started";
}

TEST(Viewer, AdditiveBlendingDrawsTheSmokeToo) {
  REQUIRE_XVFB();
  const TempDir scratch("viewer-additive-");
  const fs::path& dir = scratch.path;
  test::write_text(dir / "blob.json", blob_scene(0));
  const fs::path png = dir / "shot.png";
  const auto r = run_view(shell_word(dir / "blob.json") + " --size 960x640 --blend additive --color composition " +
                          kCamera + " --screenshot " + shell_word(png));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  Image img;
  ASSERT_TRUE(read_png(png, img)) << png;
  const Projection proj = blob_projection();
  EXPECT_GT(smoke_fraction(img, proj, {0, 0, 0}, 0.8f * kBlobRadius), 0.98);
  EXPECT_EQ(background_fraction(img, proj.viewport.x + 10, 10, proj.viewport.x + 60, 60), 1.0);
}

TEST(Viewer, PlaybackShowsTheFrameAskedFor) {
  REQUIRE_XVFB();
  const TempDir scratch("viewer-playback-");
  const fs::path& dir = scratch.path;
  // Sent off along +x at 2 m/s: by frame 3 (0.1 s) the ball is 0.2 m on,
  // clear of where it started.
  test::write_text(dir / "moving.json", blob_scene(2.0f));
  const fs::path out = dir / "run";
  const auto ran = test::run_cli("run " + shell_word(dir / "moving.json") + " --out " + shell_word(out) +
                                 " --frames 3 --quiet --threads 1");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;

  const fs::path png = dir / "frame3.png";
  const auto r = run_view(shell_word(out) + " --size 960x640 --frames 3 " + kCamera + " --screenshot " + shell_word(png));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("frame 3"), std::string::npos) << r.out;
  Image img;
  ASSERT_TRUE(read_png(png, img)) << png;
  const Projection proj = blob_projection();
  EXPECT_GT(smoke_fraction(img, proj, {0.2f, 0, 0}, 0.6f * kBlobRadius), 0.98) << "the ball where it went";
  int x = 0, y = 0;
  ASSERT_TRUE(proj.pixel({-0.1f, 0, 0}, x, y));
  EXPECT_TRUE(img.is_background(x, y)) << "where the ball no longer is, at " << x << "," << y;
  EXPECT_LT(background_fraction(img, 0, 0, viewer::kPanelWidth, kHeight), 0.2);

  // Frame 0 of the same run has the ball where it started.
  const fs::path first = dir / "frame0.png";
  const auto r0 = run_view(shell_word(out) + " --size 960x640 " + kCamera + " --screenshot " + shell_word(first));
  ASSERT_EQ(r0.exit_code, 0) << r0.err << r0.out;
  ASSERT_TRUE(read_png(first, img)) << first;
  ASSERT_TRUE(proj.pixel({-0.1f, 0, 0}, x, y));
  EXPECT_FALSE(img.is_background(x, y)) << "frame 0 has smoke at " << x << "," << y;
}

// ---------------------------------------------------------------------------
// Errors: one line, the documented exit code, and no window needed to say so

TEST(Viewer, MissingInputIsNamed) {
  const TempDir scratch("viewer-missing-");
  const fs::path& dir = scratch.path;
  const fs::path missing = dir / "no_such_scene.json";
  const auto r = test::run_cli("view " + shell_word(missing));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("wisp: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(missing.string()), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Viewer, AFileThatIsNotASceneIsNamed) {
  const TempDir scratch("viewer-not-scene-");
  const fs::path& dir = scratch.path;
  test::write_text(dir / "notes.json", "this is not JSON");
  const auto r = test::run_cli("view " + shell_word(dir / "notes.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("notes.json"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Viewer, AFolderThatIsNotARunIsNamed) {
  const TempDir scratch("viewer-not-run-");
  const fs::path& dir = scratch.path;
  const auto r = test::run_cli("view " + shell_word(dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir.string()), std::string::npos) << r.err;
}

TEST(Viewer, NoDisplayIsExplained) {
  const TempDir scratch("viewer-no-display-");
  const fs::path& dir = scratch.path;
  test::write_text(dir / "blob.json", blob_scene(0));
  const auto r = run_shell("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(wisp::test::cli_path()) + " view " +
                           shell_word(dir / "blob.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "wisp: error: cannot open a window: no display (set DISPLAY, or run under xvfb-run)\n");
}

TEST(Viewer, BadFlagsAreNamed) {
  const TempDir scratch("viewer-flags-");
  const fs::path& dir = scratch.path;
  test::write_text(dir / "blob.json", blob_scene(0));
  const std::string scene = shell_word(dir / "blob.json");
  for (const char* bad : {"--size 12", "--size 100x0", "--color rainbow", "--blend over", "--camera 1,2,3",
                          "--frames 3"}) {
    const auto r = test::run_cli("view " + scene + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    const std::string flag = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(r.err.find(flag), std::string::npos) << bad << ": " << r.err;
  }
}


// ---------------------------------------------------------------------------
// The pieces behind the window: snapshots, sorting, colours, settings and
// the simulation thread, without any GL

// Waits (polling) until `done` holds; false if it never does within a
// generous bound, so that a hang fails the test instead of stalling it.
template <class F>
bool eventually(F done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(ViewerSnapshots, TheReaderKeepsItsSnapshotWhileNewOnesArePublished) {
  viewer::SnapshotChannel channel;
  EXPECT_EQ(channel.latest(), nullptr);
  auto first = channel.acquire();
  first->time = 1;
  channel.publish(first);
  const auto held = channel.latest();
  ASSERT_NE(held, nullptr);
  first.reset();
  // Refilling may not hand out what the reader holds, however often it publishes.
  for (int k = 0; k < 5; ++k) {
    auto next = channel.acquire();
    EXPECT_NE(next.get(), held.get());
    next->time = 2 + k;
    channel.publish(std::move(next));
  }
  EXPECT_EQ(held->time, 1);
  EXPECT_EQ(channel.latest()->time, 6);
  EXPECT_GT(channel.latest()->serial, held->serial);
}

TEST(ViewerSnapshots, AirModesAirIsMarkedSoThePanelCanHideIt) {
  const SceneDef scene = test::scene_from(R"({
    "domain": {"min": [0, 0, 0], "max": [0.1, 0.1, 0.1], "boundary": "closed"},
    "ambient": {"air": true}, "solver": {"particle_spacing": 0.02}, "compositions": {"smoke": {}}, "emitters": []
  })");
  const int air = scene.air_composition();
  ASSERT_GE(air, 0);
  Particles P;
  P.resize(3);
  P.u8(P.core().composition)[1] = static_cast<uint8_t>(air);
  viewer::Snapshot s;
  viewer::fill_particles(P, scene, s);
  EXPECT_EQ(s.air, (std::vector<uint8_t>{0, 1, 0}));
  // Smoke-only scenes mark nothing.
  viewer::fill_particles(P, test::scene_from(blob_scene(0)), s);
  EXPECT_TRUE(s.air.empty());
}

TEST(ViewerSnapshots, ParticlesAreCopiedWithTheirSpeedsAndBounds) {
  const SceneDef scene = test::scene_from(blob_scene(0));
  Particles P;
  P.resize(2);
  const auto& c = P.core();
  P.f32(c.x)[1] = 1; P.f32(c.y)[1] = -2; P.f32(c.z)[1] = 0.5f;
  P.f32(c.vx)[1] = 3; P.f32(c.vy)[1] = 4;
  P.f32(c.temperature)[0] = 300; P.f32(c.temperature)[1] = 350;
  viewer::Snapshot s;
  viewer::fill_particles(P, scene, s);
  ASSERT_EQ(s.count, 2u);
  EXPECT_EQ(s.position[3], 1);
  EXPECT_EQ(s.position[4], -2);
  ASSERT_NE(s.scalar("speed"), nullptr);
  ASSERT_NE(s.scalar("temperature"), nullptr);
  EXPECT_FLOAT_EQ(s.scalar("speed")->values[1], 5);
  EXPECT_EQ(s.scalar("temperature")->range.lo, 300);
  EXPECT_EQ(s.scalar("temperature")->range.hi, 350);
  EXPECT_EQ(s.lo, (Vec3{0, -2, 0}));
  EXPECT_EQ(s.hi, (Vec3{1, 0, 0.5f}));
  // By composition, the composition's colour (0.8 grey unless set), fully visible.
  ASSERT_EQ(s.composition_rgba.size(), 2u);
  EXPECT_EQ(s.composition_rgba[0] & 0xff, 204u);
  EXPECT_EQ(s.composition_rgba[0] >> 24, 255u);

  // A scalar mode spans the ramp from its lowest value to its highest.
  std::vector<uint32_t> rgba;
  viewer::Legend legend;
  viewer::particle_colors(s, "temperature", rgba, legend);
  EXPECT_TRUE(legend.scalar);
  EXPECT_EQ(legend.range.lo, 300);
  EXPECT_EQ(legend.range.hi, 350);
  EXPECT_EQ(legend.unit, "K");
  auto byte = [](float v) { return static_cast<uint32_t>(std::lround(v * 255.0f)); };
  EXPECT_EQ(rgba[0] & 0xff, byte(viewer::ramp(0).x));
  EXPECT_EQ(rgba[1] & 0xff, byte(viewer::ramp(1).x));
}

// The colour-by list comes from the registry: the five modes of every scene
// first, in their order, then each other float attribute the frames hold,
// each with the registry's unit; an attribute added later shows up as well.
TEST(ViewerSnapshots, ColourModesAreTheRegistrysFloatAttributesAfterTheBasicFive) {
  const SceneDef scene = test::scene_from(blob_scene(0));
  Particles P;
  P.resize(3);
  const AttrId later = P.add("Y_helium", AttrType::f32, true);
  P.add("hidden", AttrType::f32, false);
  P.f32(later)[0] = 0.25f;
  P.f32(later)[2] = 0.75f;
  viewer::Snapshot s;
  viewer::fill_particles(P, scene, s);
  const auto modes = viewer::color_modes(s);
  ASSERT_GE(modes.size(), 5u);
  for (std::size_t k = 0; k < viewer::kBasicColorModes.size(); ++k) EXPECT_EQ(modes[k], viewer::kBasicColorModes[k]);
  EXPECT_NE(std::find(modes.begin(), modes.end(), "pressure"), modes.end());
  EXPECT_NE(std::find(modes.begin(), modes.end(), "Y_helium"), modes.end());
  EXPECT_EQ(std::find(modes.begin(), modes.end(), "hidden"), modes.end());  // not in frame files
  EXPECT_EQ(std::find(modes.begin(), modes.end(), "id"), modes.end());      // not a float
  EXPECT_EQ(std::count(modes.begin(), modes.end(), "temperature"), 1);

  std::vector<uint32_t> rgba;
  viewer::Legend legend;
  viewer::particle_colors(s, "Y_helium", rgba, legend);
  EXPECT_TRUE(legend.scalar);
  EXPECT_EQ(legend.range.lo, 0);
  EXPECT_EQ(legend.range.hi, 0.75f);
  EXPECT_EQ(legend.unit, "1");
  viewer::particle_colors(s, "pressure", rgba, legend);
  EXPECT_EQ(legend.unit, "Pa");
  viewer::particle_colors(s, "speed", rgba, legend);
  EXPECT_EQ(legend.unit, "m/s");
  // Composition, or a field these particles lack, has no ramp.
  viewer::particle_colors(s, "Y_argon", rgba, legend);
  EXPECT_FALSE(legend.scalar);
  EXPECT_EQ(rgba, s.composition_rgba);
  EXPECT_EQ(viewer::parse_color_mode("density"), std::optional<std::string>("density"));
  EXPECT_FALSE(viewer::parse_color_mode("rainbow"));
}

TEST(ViewerSorting, ParticlesComeFarthestFirst) {
  std::vector<float> xyz;
  for (int i = 0; i < 1000; ++i) {
    const float f = static_cast<float>((i * 7919) % 1000);
    xyz.insert(xyz.end(), {0.001f * f, 0.5f, -0.002f * f});
  }
  viewer::DepthSorter sorter;
  const Vec3 eye{0, 0, 3}, forward{0, 0, -1};
  const auto order = sorter.sort(xyz, eye, forward);
  ASSERT_EQ(order.size(), 1000u);
  std::vector<int> seen(1000, 0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    ++seen[order[k]];
    if (k > 0) {
      // Depth along the view, from the eye: never nearer than what follows.
      const float before = eye.z - xyz[3 * order[k - 1] + 2], now = eye.z - xyz[3 * order[k] + 2];
      EXPECT_GE(before, now - 1e-3f) << k;
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 1000) << "every particle exactly once";
}

TEST(ViewerSettings, EditsAreCheckedAsASceneFileIs) {
  SceneDef s = test::scene_from(blob_scene(0));
  EXPECT_TRUE(viewer::validate_settings(s).ok());
  s.solver.stiffness = -1;
  const auto bad = viewer::validate_settings(s);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().text().find("stiffness"), std::string::npos) << bad.error().text();

  const SceneDef running = test::scene_from(blob_scene(0));
  SceneDef edited = running;
  edited.solver.viscosity *= 2;
  edited.compositions[0].color = {1, 0, 0};
  EXPECT_FALSE(viewer::structural_change(running, edited));
  edited.solver.particle_spacing = 0.03f;
  EXPECT_TRUE(viewer::structural_change(running, edited));
  edited = running;
  edited.domain.max.x = 3;
  EXPECT_TRUE(viewer::structural_change(running, edited));
  EXPECT_EQ(viewer::edited_scene_path(running), "viewer-blob_edited.json");
}

class ViewerSim : public ::testing::Test {
 protected:
  void start(const SceneDef& scene, viewer::SimOptions o) {
    auto compiled = test::compiled(scene);
    SceneGeometry g(*compiled);
    sim = std::make_unique<viewer::SimThread>(compiled, std::move(g), channel, o);
  }
  // The next snapshot after `after` that satisfies `pred`.
  std::shared_ptr<const viewer::Snapshot> wait_for(uint64_t after,
                                                   const std::function<bool(const viewer::Snapshot&)>& pred) {
    std::shared_ptr<const viewer::Snapshot> s;
    const bool ok = eventually([&] {
      s = channel.latest();
      return s != nullptr && s->serial > after && pred(*s);
    });
    EXPECT_TRUE(ok) << "no such snapshot came";
    return ok ? s : nullptr;
  }
  viewer::SnapshotChannel channel;
  std::unique_ptr<viewer::SimThread> sim;  // after the channel it publishes to
};

TEST_F(ViewerSim, PlaysToTheFrameAskedForAndPauses) {
  viewer::SimOptions o;
  o.threads = 1;
  o.stop_at_frame = 2;
  start(test::scene_from(blob_scene(0)), o);
  const auto s = wait_for(0, [](const viewer::Snapshot& x) { return x.frame == 2; });
  ASSERT_NE(s, nullptr);
  EXPECT_DOUBLE_EQ(s->time, 2.0 / 30.0);
  EXPECT_GT(s->count, 1000u);
  EXPECT_GT(s->steps, 0u);
  EXPECT_TRUE(eventually([&] { return !sim->status().playing; }));
  EXPECT_EQ(channel.latest()->frame, 2) << "paused there";
}

TEST_F(ViewerSim, EditsApplyToTheRunningStateAndStructuralOnesWaitForReset) {
  viewer::SimOptions o;
  o.threads = 1;
  o.playing = false;
  const SceneDef scene = test::scene_from(blob_scene(0));
  start(scene, o);
  auto s = wait_for(0, [](const viewer::Snapshot& x) { return x.count > 0; });
  ASSERT_NE(s, nullptr);
  const std::size_t count = s->count;
  sim->step_once();
  s = wait_for(s->serial, [](const viewer::Snapshot& x) { return x.steps == 1; });
  ASSERT_NE(s, nullptr);
  const double t1 = s->time;

  // A new colour: taken by the running world, which carries on from where it was.
  SceneDef red = scene;
  red.compositions[0].color = {1, 0, 0};
  auto valid = viewer::validate_settings(red);
  ASSERT_TRUE(valid.ok());
  sim->apply(*valid, viewer::structural_change(scene, *valid));
  // Taken while paused, without a step, and shown at once.
  s = wait_for(s->serial, [](const viewer::Snapshot& x) { return (x.composition_rgba[0] & 0xffffff) == 0x0000ffu; });
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->steps, 1u);
  EXPECT_EQ(s->time, t1);
  EXPECT_NE(sim->status().notice.find("applied"), std::string::npos) << sim->status().notice;
  EXPECT_FALSE(sim->status().reset_pending);
  sim->step_once();
  s = wait_for(s->serial, [](const viewer::Snapshot& x) { return x.steps == 2; });
  ASSERT_NE(s, nullptr);
  EXPECT_GT(s->time, t1) << "the state carried over: time went on";
  EXPECT_EQ(s->count, count);
  EXPECT_EQ(s->composition_rgba[0] & 0xffffff, 0x0000ffu) << "still red";

  // A coarser spacing: kept for the reset, which then builds fewer particles.
  SceneDef coarse = *valid;
  coarse.solver.particle_spacing = 0.04f;
  valid = viewer::validate_settings(coarse);
  ASSERT_TRUE(valid.ok());
  ASSERT_TRUE(viewer::structural_change(scene, *valid));
  sim->apply(*valid, true);
  EXPECT_TRUE(eventually([&] { return sim->status().reset_pending; }));
  EXPECT_NE(sim->status().notice.find("reset"), std::string::npos) << sim->status().notice;
  sim->reset();
  s = wait_for(s->serial, [](const viewer::Snapshot& x) { return x.steps == 0; });
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->time, 0);
  EXPECT_LT(s->count, count / 4) << "twice the spacing: an eighth of the particles";
  EXPECT_EQ(s->composition_rgba[0] & 0xffffff, 0x0000ffu) << "and the earlier edit kept";
  EXPECT_FALSE(sim->status().reset_pending);
}

#else  // the viewer is not built

TEST(Viewer, SaysItIsNotBuilt) {
  const auto r = test::run_cli("view " + test::source_path("scenes/default.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("without the viewer"), std::string::npos) << r.err;
}

#endif

}  // namespace
}  // namespace wisp
