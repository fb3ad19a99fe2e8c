#pragma once
// What a run writes frame by frame, as a list the runner walks: each
// output's folder, whether the scene asks for it, which frames get a file,
// how one is written, and what becomes of an earlier run's files in its
// folder. Adding an output is one entry in scene_outputs().

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "wisp/error.h"
#include "wisp/geometry.h"
#include "wisp/run.h"
#include "wisp/scene.h"
#include "wisp/world.h"

namespace wisp {

// Makes folder p and its parents; the error names p.
Status make_dir(const std::filesystem::path& p);

struct Output {
  std::string folder;        // in the run folder; the marker lists it as folder + "/"
  bool enabled = true;       // off: never written, and an earlier run's files there are removed
  bool made_first = false;   // its folder is made before frame 0 (else its writer makes it)
  int every = 1;             // frames f with f % every == 0 get a file; 0: none
  bool last_frame = true;    // and the run's last frame, whatever `every` says
  bool after_stats = false;  // written after the frame's stats line, not with its files
  std::function<std::string(int frame)> file_name;  // frame f's file in `folder`
  std::function<Status(int frame)> write;
  // Once the run has reached its end (not when stopped); warnings go to `warn`.
  std::function<Status(const std::function<void(const std::string&)>& warn)> finish;

  bool due(int frame, int last) const {
    return enabled && every > 0 && (frame % every == 0 || (last_frame && frame == last));
  }
};

// What the writers read, and the sizes they leave for the runner's disk check.
struct OutputContext {
  const SceneDef& scene;
  const World& world;
  SceneGeometry& geometry;     // posed at each rendered frame's time
  std::filesystem::path dir;   // the run folder
  // A spread run's other processes, with whom every file of the frame and
  // its stats are made (each process holds its own particles).
  RunPeers* peers = nullptr;
  std::size_t frame_bytes = 0;       // about what the last frame's particle file took
  std::size_t checkpoint_bytes = 0;  // what the last checkpoint took
};

// frames, deposits, render, vdb, vtk, previews (written in this order with
// each frame), then checkpoints (after the frame's stats line).
std::vector<Output> scene_outputs(OutputContext& c);

// The frame, preview or checkpoint files in dir, by frame number.
std::vector<std::pair<int, std::filesystem::path>> numbered_files(const std::filesystem::path& dir);
// A checkpoint of the world now, named by the last frame written before its
// state: one written when a run is stopped holds a state between that frame and the next.
Status write_checkpoint(OutputContext& c, int frame);

// The marker's entries of the outputs the scene asks for.
std::vector<std::string> output_entries(const std::vector<Output>& outputs);
// The folders made before frame 0.
Status make_output_folders(const std::vector<Output>& outputs, const std::filesystem::path& dir);
// Temporary files a killed run left in the outputs' folders.
void remove_unfinished_outputs(const std::vector<Output>& outputs, const std::filesystem::path& dir);
// Resuming from the checkpoint of frame `from`: every output's later files go,
// to be made again.
void remove_outputs_after(const std::vector<Output>& outputs, const std::filesystem::path& dir, int from);
// A new run once its frame 0 is written: an earlier run's other frames go,
// and all of the files of the outputs this run does not write (yet).
void remove_earlier_outputs(const std::vector<Output>& outputs, const std::filesystem::path& dir, int last);

}  // namespace wisp
