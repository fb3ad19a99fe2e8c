// A video of the rendered frames, made by ffmpeg (the one outside program
// wisp uses, and only for this). ffmpeg reads a numbered sequence, so the
// frames chosen (every Nth, and the last) are linked as 0, 1, 2, ... in a
// scratch folder first; it writes to a temporary name that is renamed into
// place once it exits cleanly, so no half-written video is ever left.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "wisp/render.h"

extern char** environ;

namespace wisp {
namespace {

namespace fs = std::filesystem;

// The program's path on PATH, or "" when it is not there.
std::string find_on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

// The last non-empty line of a file (what ffmpeg said before failing).
std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// Runs argv with stdin from /dev/null and stderr into `log`; its exit status, or -1.
int run_program(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

Expected<VideoResult> make_video(const std::string& out_dir, const std::vector<int>& frames, double fps,
                                 const std::string& format, const std::string& name, const std::string& program) {
  if (format != "mp4" && format != "gif") {
    return Error{Error::Kind::invalid_input, "video", fmt::format("must be mp4 or gif, not \"{}\"", format)};
  }
  VideoResult result;
  const std::string ffmpeg = find_on_path(program);
  if (ffmpeg.empty()) {
    result.warning = fmt::format("{} is not installed: the frames are in {}; install {} for a video", program,
                                 out_dir, program);
    return result;
  }
  if (frames.empty()) return Error{Error::Kind::invalid_input, out_dir, "no frames to make a video of"};
  std::error_code ec;
  const fs::path dir = fs::absolute(out_dir, ec);
  const fs::path scratch = dir / fmt::format(".video-{}", ::getpid());
  fs::remove_all(scratch, ec);
  if (!fs::create_directories(scratch, ec) && ec) {
    return Error{Error::Kind::io, scratch.string(), "cannot create the video's scratch folder: " + ec.message()};
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    fs::create_symlink(dir / render_file_name(frames[i]), scratch / fmt::format("frame_{:05d}.png", i), ec);
    if (ec) {
      fs::remove_all(scratch, ec);
      return Error{Error::Kind::io, scratch.string(), "cannot link the frames for the video: " + ec.message()};
    }
  }
  const fs::path final_path = dir / (name + "." + format);
  const fs::path tmp = dir / fmt::format(".{}.{}.tmp-{}", name, format, ::getpid());
  std::vector<std::string> args = {ffmpeg, "-nostdin", "-y", "-loglevel", "error",
                                   "-framerate", fmt::format("{:g}", fps),
                                   "-i", (scratch / "frame_%05d.png").string()};
  if (format == "mp4") {
    // yuv420p plays everywhere, and needs even sides.
    for (const char* a : {"-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
                          "-f", "mp4"}) {
      args.emplace_back(a);
    }
  } else {
    // A palette made from the frames themselves: smoke's greys band in the default one.
    for (const char* a : {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse", "-f", "gif"}) args.emplace_back(a);
  }
  args.push_back(tmp.string());
  const fs::path log = scratch / "ffmpeg.log";
  const int status = run_program(args, log);
  const std::string said = last_line(log);
  fs::remove_all(scratch, ec);
  if (status != 0) {
    fs::remove(tmp, ec);
    return Error{Error::Kind::io, final_path.string(),
                 status < 0 ? fmt::format("{} could not be started", ffmpeg)
                            : fmt::format("{} failed (exit {}){}{}", program, status, said.empty() ? "" : ": ", said)};
  }
  fs::rename(tmp, final_path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    return Error{Error::Kind::io, final_path.string(), "cannot rename the video into place: " + why};
  }
  result.path = final_path.string();
  return result;
}

}  // namespace wisp
