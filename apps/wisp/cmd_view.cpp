// wisp view SCENE|DIR [--size WxH] [--color MODE] [--blend MODE] [--threads N] [--camera X,Y,Z:TX,TY,TZ]
//                     [--paused] [--screenshot PATH --frames N] [--benchmark SECONDS]
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "commands.h"

#ifdef WISP_HAS_VIEWER
#include "viewer/viewer.h"
#endif

namespace wisp::cli {
namespace {

struct ViewArgs {
  std::string input;
  std::string size = "1280x800";
  std::string color;
  std::string blend = "alpha";
  std::string camera;
  std::string screenshot;
  int frames = -1;
  int threads = 0;
  bool paused = false;
  double benchmark = 0;
};

#ifdef WISP_HAS_VIEWER

Error bad_option(const std::string& option, const std::string& message) {
  return Error{Error::Kind::invalid_input, option, message};
}

// "1280x800"
bool parse_size(const std::string& text, int& w, int& h) {
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !in.eof()) return false;
  return w >= 64 && h >= 64 && w <= 16384 && h <= 16384;
}

// "X,Y,Z"
bool parse_point(const std::string& text, Vec3& p) {
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  if (!(in >> p.x >> c1 >> p.y >> c2 >> p.z) || c1 != ',' || c2 != ',' || !in.eof()) return false;
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

Expected<viewer::ViewOptions> options_from(const ViewArgs& a) {
  viewer::ViewOptions o;
  o.input = a.input;
  if (!parse_size(a.size, o.width, o.height)) {
    return bad_option("--size", "expected WIDTHxHEIGHT in pixels, each 64 to 16384, e.g. 1280x800; got \"" + a.size + "\"");
  }
  if (!a.color.empty()) {
    o.color = viewer::parse_color_mode(a.color);
    if (!o.color) {
      return bad_option("--color",
                        "expected composition, temperature, age, speed or density; got \"" + a.color + "\"");
    }
  }
  if (a.blend == "alpha") {
    o.blend = viewer::Blend::alpha;
  } else if (a.blend == "additive") {
    o.blend = viewer::Blend::additive;
  } else {
    return bad_option("--blend", "expected alpha or additive; got \"" + a.blend + "\"");
  }
  if (!a.camera.empty()) {
    const auto colon = a.camera.find(':');
    viewer::FixedCamera c;
    if (colon == std::string::npos || !parse_point(a.camera.substr(0, colon), c.eye) ||
        !parse_point(a.camera.substr(colon + 1), c.target) || c.eye == c.target) {
      return bad_option("--camera", "expected EYE:TARGET as X,Y,Z:TX,TY,TZ in m (two different points); got \"" +
                                        a.camera + "\"");
    }
    o.camera = c;
  }
  if (a.frames >= 0 && a.screenshot.empty()) {
    return bad_option("--frames", "goes with --screenshot PATH: the frames to advance before the picture");
  }
  o.screenshot = a.screenshot;
  o.frames = a.frames < 0 ? 0 : a.frames;
  o.threads = a.threads;
  o.paused = a.paused;
  o.benchmark_seconds = a.benchmark;
  return o;
}

int view(const ViewArgs& a) {
  auto options = options_from(a);
  if (!options) return report(options.error());
  auto result = viewer::run_viewer(*options);
  if (!result) return report(result.error());
  const viewer::ViewReport& r = *result;
  if (options->benchmark_seconds > 0) {
    std::printf("wisp: view: %zu particles, %.1f fps (draw, %llu frames in %.1f s), %dx%d, %s blending, simulation %s\n",
                r.particles, r.fps, static_cast<unsigned long long>(r.frames_drawn), r.seconds, r.width, r.height,
                options->blend == viewer::Blend::alpha ? "alpha" : "additive", r.simulating ? "running" : "paused");
  } else if (!options->screenshot.empty()) {
    std::printf("wisp: view: frame %d, %zu particles: screenshot %s\n", r.shown_frame, r.particles,
                options->screenshot.c_str());
  }
  return exit_ok;
}

#else

int view(const ViewArgs&) {
  return report(Error{Error::Kind::invalid_input, "",
                      "this wisp was built without the viewer; rebuild with -DWISP_BUILD_VIEWER=ON "
                      "(it needs GLFW 3.3, libepoxy and Dear ImGui)"});
}

#endif

}  // namespace

void add_view(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "Watch a scene simulate live, or play back a finished run, in a window");
  cmd->add_option("input", args->input, "Scene file (JSON) or the output folder of wisp run")->required();
  cmd->add_option("--size", args->size, "Window size WIDTHxHEIGHT in pixels (default 1280x800)");
  cmd->add_option("--color", args->color,
                  "Colour particles by composition, temperature, age, speed or density "
                  "(default: the scene's output.preview_color)");
  cmd->add_option("--blend", args->blend, "alpha (sorted back to front, default) or additive");
  cmd->add_option("--threads", args->threads, "Simulation threads (default: every core but one, which draws)")->check(CLI::Range(1, 4096));
  cmd->add_option("--camera", args->camera, "A fixed camera X,Y,Z:TX,TY,TZ (eye and target, m)");
  cmd->add_flag("--paused", args->paused, "Start paused");
  auto* shot = cmd->add_option("--screenshot", args->screenshot,
                               "Advance --frames frames, save a PNG of the window to PATH and exit");
  cmd->add_option("--frames", args->frames, "Frames to advance before --screenshot (default 0)")
      ->check(CLI::Range(0, 10000000));
  cmd->add_option("--benchmark", args->benchmark,
                  "Draw for this many seconds with the camera turning, then print the frame rate and exit")
      ->check(CLI::Range(0.1, 3600.0))
      ->excludes(shot);
  cmd->callback([args, &exit_code] { exit_code = view(*args); });
}

}  // namespace wisp::cli
