#include "run/outputs.h"

#include <algorithm>
#include <regex>

#include <fmt/format.h>

#include "wisp/export.h"
#include "wisp/io.h"
#include "wisp/render.h"
#include "wisp/run.h"
#include "wisp/run_folder.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace fs = std::filesystem;

Status make_dir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) return Error{Error::Kind::io, p.string(), fmt::format("cannot create folder: {}", ec.message())};
  return std::nullopt;
}

namespace {

// Files of frames after `after`: an earlier run into the same folder must not
// leave any of them behind to mix with this run's.
void remove_frames_after(const fs::path& dir, int after) {
  std::error_code ec;
  for (const auto& [f, p] : numbered_files(dir)) {
    if (f > after) fs::remove(p, ec);
  }
}

std::string numbered(int frame, const char* ext) { return fmt::format("frame_{:05d}{}", frame, ext); }

Output frames(OutputContext& c) {
  Output o;
  o.folder = "frames";
  o.made_first = true;
  o.file_name = frame_file_name;
  o.write = [&c](int f) -> Status {
    const std::string path = (c.dir / "frames" / frame_file_name(f)).string();
    if (c.peers) {
      auto bytes = c.peers->write_frame(path, c.world);
      if (!bytes) return bytes.error();
      c.frame_bytes = *bytes + 4096;
      return std::nullopt;
    }
    const Particles& P = c.world.particles();
    c.frame_bytes = P.size() * P.exported_bytes() + 4096;
    return write_ply(path, P);
  };
  return o;
}

// The colliders' deposition maps, one point set a frame, when any takes aerosol.
Output deposits(OutputContext& c) {
  Output o;
  o.folder = "deposits";
  o.enabled = std::any_of(c.scene.colliders.begin(), c.scene.colliders.end(), [](const ColliderDef& k) {
    return k.material.deposition > 0 || (k.material.porosity > 0 && k.material.filtering > 0);
  });
  o.made_first = true;
  o.file_name = frame_file_name;
  o.write = [&c](int f) {
    std::vector<std::vector<DepositPoint>> maps;
    for (std::size_t k = 0; k < c.scene.colliders.size(); ++k) maps.push_back(c.world.deposits(k));
    return write_file_atomic((c.dir / "deposits" / frame_file_name(f)).string(), encode_deposits_ply(maps));
  };
  return o;
}

// Volume renders of the frames (output.render), from the colliders as the
// scene places them at each frame's time, and the video of them all.
Output render(OutputContext& c) {
  const RenderDef& render = c.scene.output.render;
  Output o;
  o.folder = "render";
  o.enabled = render.enabled;
  o.made_first = true;
  o.every = render.every;
  o.file_name = render_file_name;
  o.write = [&c, &render](int f) {
    const std::string path = (c.dir / "render" / render_file_name(f)).string();
    if (c.peers) return c.peers->write_frame_file(FrameFile::render, path, c.world, c.geometry);
    const Image image = render_particles(c.world.particles(), c.geometry, c.scene, render, c.world.time());
    return write_file_atomic(path, encode_png(image));
  };
  // Every frame rendered into the folder, this run's and, when it was
  // resumed, the earlier part's.
  if (!render.video.empty()) {
    o.finish = [&c, &render](const std::function<void(const std::string&)>& warn) -> Status {
      const fs::path dir = c.dir / "render";
      std::vector<int> rendered;
      for (const auto& [f, p] : numbered_files(dir)) rendered.push_back(f);
      auto video = make_video(dir.string(), rendered, c.scene.output.fps / static_cast<float>(render.every),
                              render.video, slug(c.scene.name));
      if (!video) return video.error();
      if (!video->warning.empty()) warn(video->warning);
      return std::nullopt;
    };
  }
  return o;
}

// Exports for other tools, beside the frames (output.export): one format each.
Output exported(OutputContext& c, bool vdb) {
  const ExportDef& exports = c.scene.output.exports;
  Output o;
  o.folder = vdb ? "vdb" : "vtk";
  o.enabled = vdb ? exports.vdb : exports.vtk;
  o.every = exports.every;
  const char* ext = vdb ? ".vdb" : exports.vtk_kind == VtkKind::polydata ? ".vtp" : ".vtu";
  o.file_name = [ext](int f) { return numbered(f, ext); };
  ExportDef one = exports;
  one.vdb = vdb;
  one.vtk = !vdb;
  o.write = [&c, one, vdb, ext, name = o.file_name](int f) -> Status {
    if (!c.peers) return export_frame(c.world.particles(), c.scene, one, c.dir.string(), f);
    const fs::path folder = c.dir / (vdb ? "vdb" : "vtk");
    if (Status e = make_dir(folder)) return e;
    if (Status e = c.peers->write_frame_file(vdb ? FrameFile::vdb : FrameFile::vtk, (folder / name(f)).string(),
                                             c.world, c.geometry)) {
      return e;
    }
    return vdb ? std::nullopt : write_vtk_series(folder.string(), c.scene, ext);
  };
  return o;
}

Output previews(OutputContext& c) {
  Output o;
  o.folder = "previews";
  o.made_first = true;
  o.every = c.scene.output.preview_every;
  o.file_name = preview_file_name;
  o.write = [&c](int f) {
    const std::string path = (c.dir / "previews" / preview_file_name(f)).string();
    if (c.peers) return c.peers->write_frame_file(FrameFile::preview, path, c.world, c.geometry);
    return write_preview(path, c.world.particles(), c.scene, preview_range(c.scene),
                         c.world.collider_surfaces(kPreviewSurfaceResolution));
  };
  return o;
}

Output checkpoints(OutputContext& c) {
  Output o;
  o.folder = "checkpoints";
  o.every = c.scene.output.checkpoint_every;
  o.last_frame = false;
  o.after_stats = true;
  o.file_name = checkpoint_file_name;
  o.write = [&c, every = o.every](int f) -> Status {
    if (Status e = write_checkpoint(c, f)) return e;
    // The one before stays, for when this one is found damaged.
    std::error_code ec;
    for (const auto& [g, p] : numbered_files(c.dir / "checkpoints")) {
      if (g < f - every) fs::remove(p, ec);
    }
    return std::nullopt;
  };
  return o;
}

}  // namespace

std::vector<Output> scene_outputs(OutputContext& c) {
  std::vector<Output> out;
  out.push_back(frames(c));
  out.push_back(deposits(c));
  out.push_back(render(c));
  out.push_back(exported(c, true));
  out.push_back(exported(c, false));
  out.push_back(previews(c));
  out.push_back(checkpoints(c));
  return out;
}

std::vector<std::pair<int, fs::path>> numbered_files(const fs::path& dir) {
  static const std::regex name(R"((frame|checkpoint)_(\d{5,9})\.(ply|png|wisp|vdb|vtp|vtu))");
  std::error_code ec;
  std::vector<std::pair<int, fs::path>> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, m, name)) found.emplace_back(std::stoi(m[2]), entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

Status write_checkpoint(OutputContext& c, int frame) {
  const fs::path dir = c.dir / "checkpoints";
  if (Status e = make_dir(dir)) return e;
  const std::string path = (dir / checkpoint_file_name(frame)).string();
  if (c.peers) {
    auto bytes = c.peers->write_checkpoint(path, frame, c.world);
    if (!bytes) return bytes.error();
    c.checkpoint_bytes = *bytes;
    return std::nullopt;
  }
  const std::string cp = encode_checkpoint(frame, scene_fingerprint(c.scene), c.world.save_state());
  c.checkpoint_bytes = cp.size();
  return write_file_atomic(path, cp);
}

std::vector<std::string> output_entries(const std::vector<Output>& outputs) {
  std::vector<std::string> entries;
  for (const Output& o : outputs) {
    if (o.enabled) entries.push_back(o.folder + "/");
  }
  return entries;
}

Status make_output_folders(const std::vector<Output>& outputs, const fs::path& dir) {
  for (const Output& o : outputs) {
    if (!o.enabled || !o.made_first) continue;
    if (Status e = make_dir(dir / o.folder)) return e;
  }
  return std::nullopt;
}

void remove_unfinished_outputs(const std::vector<Output>& outputs, const fs::path& dir) {
  for (const Output& o : outputs) remove_unfinished_files(dir.string(), o.folder);
}

void remove_outputs_after(const std::vector<Output>& outputs, const fs::path& dir, int from) {
  for (const Output& o : outputs) remove_frames_after(dir / o.folder, from);
}

void remove_earlier_outputs(const std::vector<Output>& outputs, const fs::path& dir, int last) {
  for (const Output& o : outputs) {
    // Only files wisp names, in the folders its marker lists: a person's own
    // files there, and the folders holding them, stay.
    if (o.after_stats) {
      remove_wisp_files(dir.string(), o.folder);  // none of this run's is written yet
      continue;
    }
    remove_frames_after(dir / o.folder, 0);
    std::error_code ec;
    if (!o.enabled) remove_wisp_files(dir.string(), o.folder);
    else if (!o.due(0, last)) fs::remove(dir / o.folder / o.file_name(0), ec);
  }
}

}  // namespace wisp
