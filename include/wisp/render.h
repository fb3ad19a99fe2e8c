#pragma once
// The offline volume renderer (wisp render, and output.render in scenes):
// a frame's particles splatted to a density grid (volume.h), ray-marched
// with Beer-Lambert extinction and single scattering from one light and the
// sky, with the colliders and the ground as shaded surfaces, to linear RGB
// images and sRGB PNGs; a run's frames to a folder of PNGs, and those to a
// video with ffmpeg. src/render/*.cpp document the lighting model where it is
// implemented; the same frame renders to the same bytes for any thread count.
// Previews are a cheap preset of the same pipeline (render_preview below).

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "wisp/camera.h"
#include "wisp/error.h"
#include "wisp/frames.h"
#include "wisp/geometry.h"
#include "wisp/image.h"
#include "wisp/particles.h"
#include "wisp/scene.h"
#include "wisp/volume.h"

namespace wisp {

// Checks the settings a scene or the command line gave (sizes, steps,
// colours, the camera, the video format); errors name output.render.<key>.
Status validate_render(const RenderDef& render);

// One frame of the grid from render's camera: smoke, colliders (as
// `geometry` is posed now: set_time() it to the frame's time first), the
// ground and the background. threads = 0: every core.
Image render_volume(const VolumeGrid& grid, const SceneGeometry& geometry, const SceneDef& scene,
                    const RenderDef& render, int threads = 0);

// Splats the particles (render.voxel, optics only), poses the colliders at
// `time` (s) and renders: one frame of a run, for wisp render and for `wisp
// run` with output.render.
Image render_particles(const Particles& particles, SceneGeometry& geometry, const SceneDef& scene,
                       const RenderDef& render, double time, int threads = 0);
// How render_particles splats them.
SplatOptions render_splat_options(const RenderDef& render);

// Previews: the cheap preset of the pictures above. The same camera
// (default_framing() of the domain), Image and PNG writer, but no volume and
// no lighting: each particle a soft disc coloured by temperature (blue below
// ambient, grey at it, orange to yellow above) or by the aerosol it carries
// (output.preview_color), over the domain box and the colliders drawn as
// lines, tone-mapped with ToneMap::preview. A glance at what happened.
struct PreviewRange {
  float t_lo, t_hi;  // K, the temperatures the colour ramp spans
};
// The ambient temperature and every emitter's.
PreviewRange preview_range(const SceneDef& scene);
// `surfaces`: per collider, points on its surface as it is now
// (World::collider_surfaces(kPreviewSurfaceResolution)); a collider without
// them is drawn from the scene.
constexpr int kPreviewSurfaceResolution = 64;
// With `join`, of every process's particles: the image on join->first (the
// same bits as one process's of them all), an empty one on the others.
Image render_preview(const Particles& particles, const SceneDef& scene, PreviewRange range,
                     const std::vector<std::vector<Vec3>>& surfaces = {}, const PieceJoin* join = nullptr);
std::string encode_preview_png(const Particles& particles, const SceneDef& scene, PreviewRange range,
                               const std::vector<std::vector<Vec3>>& surfaces = {});
// encode_preview_png() written atomically to path.
Status write_preview(const std::string& path, const Particles& particles, const SceneDef& scene,
                     PreviewRange range, const std::vector<std::vector<Vec3>>& surfaces = {});

// The frames of `available` (ascending) within [first, last] that are
// multiples of `every`, and the last of them always.
std::vector<int> select_frames(const std::vector<int>& available, int every, int first, int last);
// frame_00012.png
std::string render_file_name(int frame);

struct VideoResult {
  std::string path;      // the video written, or empty
  std::string warning;   // why there is none, when ffmpeg is missing
};

// out_dir/<name>.mp4 or .gif of the PNGs render_run wrote for `frames` (in
// that order, consecutive in the video whatever their numbers) at `fps`,
// made by ffmpeg and renamed into place when whole. Without ffmpeg on PATH it
// writes nothing and says so in the warning; ffmpeg failing is an io error.
// `program` names the encoder to look for on PATH (tests name a missing one).
Expected<VideoResult> make_video(const std::string& out_dir, const std::vector<int>& frames, double fps,
                                 const std::string& format, const std::string& name,
                                 const std::string& program = "ffmpeg");

struct RenderFrameProgress {
  int frame = 0;         // the frame number just written
  int done = 0;          // frames written so far, this one included
  int total = 0;         // frames to write
  double seconds = 0;    // wall time of this frame (read, splat, render, encode, write)
  std::string path;      // the PNG
};

struct RenderRunOptions {
  int first = 0;                                   // the first frame number to render
  int last = std::numeric_limits<int>::max();      // the last, inclusive
  int threads = 0;                                 // 0 = every core
  std::function<void(const RenderFrameProgress&)> on_frame;
};

struct RenderRunSummary {
  std::vector<int> frames;   // rendered, ascending
  double seconds = 0;        // wall time of all frames
  double mean_seconds = 0;   // per frame
  VideoResult video;         // when render.video is set
  int empty_frames = 0;      // rendered with no visible aerosol (visible_aerosol_mass() of 0)
};

// Renders out_dir/frame_NNNNN.png (atomically) for the run's frames that
// select_frames(run.frames, render.every, first, last) picks, then the video
// render.video asks for (named after the scene). Fails with invalid_input for
// bad settings or a range with no frames, and io when out_dir cannot be made
// or written or a frame file cannot be read.
Expected<RenderRunSummary> render_run(const RunFolder& run, const RenderDef& render, const std::string& out_dir,
                                      const RenderRunOptions& options = {});

}  // namespace wisp
