// wisp view's entry: what the input is, the geometry and the window, then
// the loop. Inputs are checked before a window is opened, so a mistyped path
// is reported as such on a machine without a display too.
#include "viewer/viewer.h"

#include <fmt/format.h>

#include <filesystem>
#include <utility>
#include <vector>

#include "viewer/app.h"
#include "viewer/controls.h"
#include "wisp/frames.h"
#include "wisp/geometry.h"
#include "wisp/scene_load.h"

namespace wisp::viewer {
namespace {

// Collider surfaces are tessellated once, on a grid of this many cells
// along each collider's longest side.
constexpr int kMeshResolution = 80;

// Each collider's surface in its rest frame, within the domain (planes are
// unbounded), or within the domain and as far again around it for a collider
// that moves: its rest pose may lie outside where it will go.
std::vector<SurfaceMesh> collider_meshes(const SceneGeometry& g, const SceneDef& scene) {
  std::vector<SurfaceMesh> meshes;
  const Vec3 lo = scene.domain.min, hi = scene.domain.max, ext = hi - lo;
  for (std::size_t c = 0; c < g.size(); ++c) {
    const bool moves = c < scene.colliders.size() && scene.colliders[c].motion.moves();
    const Vec3 pad = moves ? ext : ext * 0.01f;
    meshes.push_back(g.rest_mesh(c, lo - pad, hi + pad, kMeshResolution));
  }
  return meshes;
}

Expected<Graphics> open_graphics(const ViewOptions& o, const std::string& title, const SceneGeometry& geometry,
                                 const SceneDef& scene) {
  Graphics g;
  auto window = Window::open(o.width, o.height, title);
  if (!window) return window.error();
  g.window = std::move(*window);
  auto gui = Gui::create(g.window->handle());
  if (!gui) return gui.error();
  g.gui = std::move(*gui);
  queue_input(g.window->handle());
  auto particles = ParticleRenderer::create();
  if (!particles) return particles.error();
  g.particles = std::move(*particles);
  std::vector<bool> containers;
  for (std::size_t c = 0; c < geometry.size(); ++c) containers.push_back(geometry.container(c));
  auto surfaces = SurfaceRenderer::create(collider_meshes(geometry, scene), containers);
  if (!surfaces) return surfaces.error();
  g.surfaces = std::move(*surfaces);
  auto box = BoxRenderer::create();
  if (!box) return box.error();
  g.box = std::move(*box);
  return g;
}

}  // namespace

Expected<ViewReport> run_viewer(const ViewOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto kind = fs::status(o.input, ec).type();
  if (kind == fs::file_type::not_found || (ec && kind == fs::file_type::none)) {
    return Error{Error::Kind::invalid_input, o.input,
                 "no such file or folder; expected a scene file (.json) or the output folder of wisp run"};
  }
  if (kind == fs::file_type::directory) {
    auto run = open_run(o.input);
    if (!run) return run.error();
    SceneGeometry geometry(*run->compiled);
    auto gfx = open_graphics(o, fmt::format("wisp view: {} ({})", run->scene.name, o.input), geometry, run->scene);
    if (!gfx) return gfx.error();
    App app(o, std::move(*run), std::move(geometry), std::move(*gfx));
    return app.run();
  }
  auto scene = load_compiled_scene(o.input);
  if (!scene) return scene.error();
  SceneGeometry geometry(**scene);
  auto gfx = open_graphics(o, fmt::format("wisp view: {}", (*scene)->def().name), geometry, (*scene)->def());
  if (!gfx) return gfx.error();
  App app(o, std::move(*scene), std::move(geometry), std::move(*gfx));
  return app.run();
}

}  // namespace wisp::viewer
