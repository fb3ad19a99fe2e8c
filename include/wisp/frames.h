#pragma once
// Reading back what `wisp run` left in its output folder: the resolved scene
// and the frame files, for the renderer, the exporters and the viewer's
// playback. A frame becomes a Particles set with the attributes the file
// holds, under their names, so every consumer walks the same registry it
// walks for a live World.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "wisp/compiled_scene.h"
#include "wisp/error.h"
#include "wisp/particles.h"
#include "wisp/scene.h"

namespace wisp {

struct RunFolder {
  std::string dir;
  SceneDef scene;            // from scene.resolved.json
  std::shared_ptr<const CompiledScene> compiled;  // the same, with its colliders built
  std::vector<int> frames;   // the frame numbers found in frames/, ascending
  std::string frame_path(int frame) const;  // dir/frames/frame_NNNNN.ply
  double frame_time(int frame) const { return frame / static_cast<double>(scene.output.fps); }
};

// Fails with invalid_input naming the folder when it is not a run's output
// (no scene.resolved.json or no frames), and with the scene's own error when
// its scene does not load.
Expected<RunFolder> open_run(const std::string& dir);

// One frame file as particles: the core attributes (x ... id) and every other
// column under its own name and type. Fails, naming the file, with an io
// error for a file that cannot be opened, invalid_input ("damaged frame
// file: ...") for a damaged one; the header is read by wisp/io.h's
// parse_ply_header, as read_ply() reads it.
Expected<Particles> read_frame(const std::string& path);
// The same from bytes already read; `path` names them in errors.
Expected<Particles> decode_frame(std::string_view bytes, const std::string& path);

}  // namespace wisp
