#include "resume_check.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "wisp/io.h"
#include "wisp/run.h"

namespace wisp {
namespace fs = std::filesystem;

namespace {

// Whether a frame file is whole: its header reads (parse_ply_header, as
// read_frame reads it) and its size is what the header says. The rows are
// not read: a resume of a long run has thousands.
bool whole_ply(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::string head(65536, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const auto layout = parse_ply_header(head);
  if (!layout) return false;
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  return !ec && !check_ply_size(*layout, static_cast<std::size_t>(size));
}

// "frame_00003.ply, frame_00004.ply and 2 more".
std::string some_frames(const std::vector<int>& frames) {
  std::string s;
  for (std::size_t k = 0; k < frames.size() && k < 4; ++k) s += (k ? ", " : "") + frame_file_name(frames[k]);
  if (frames.size() > 4) s += fmt::format(" and {} more", frames.size() - 4);
  return s;
}

// The number of leading lines of the stats that are frames 0, 1, ... in
// order, each whole (ending in a newline), up to from + 1.
int whole_stats_lines(const std::string& text, int from) {
  std::size_t at = 0;
  int k = 0;
  for (; k <= from && at < text.size(); ++k) {
    const auto nl = text.find('\n', at);
    if (nl == std::string::npos) break;
    const std::string line = text.substr(at, nl - at);
    if (line.rfind(fmt::format("{{\"frame\":{},", k), 0) != 0 || line.back() != '}') break;
    at = nl + 1;
  }
  return k;
}

}  // namespace

Expected<int> check_resume_outputs(const std::string& dir, int from, bool force,
                                   const std::function<void(const std::string&)>& warn) {
  std::vector<std::string> problems;
  const fs::path stats = fs::path(dir) / "stats.jsonl";
  int keep = 0;
  std::error_code ec;
  if (!fs::is_regular_file(stats, ec)) {
    problems.push_back(fmt::format("{}: is missing", stats.string()));
  } else {
    std::ifstream in(stats, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    keep = whole_stats_lines(ss.str(), from);
    if (keep <= from) {
      const std::string held = keep == 0 ? std::string("no whole record of frame 0")
                                         : fmt::format("whole records of frames 0 to {} only", keep - 1);
      problems.push_back(fmt::format("{}: holds {} (line {} is damaged or missing)", stats.string(), held, keep + 1));
    }
  }
  std::vector<int> missing, damaged;
  for (int f = 0; f <= from; ++f) {
    const fs::path p = fs::path(dir) / "frames" / frame_file_name(f);
    if (!fs::exists(p, ec)) missing.push_back(f);
    else if (!whole_ply(p)) damaged.push_back(f);
  }
  const fs::path frames = fs::path(dir) / "frames";
  if (!missing.empty()) problems.push_back(fmt::format("{}: {} missing", frames.string(), some_frames(missing)));
  if (!damaged.empty()) {
    problems.push_back(fmt::format("{}: {} damaged (cut short, or not a frame file)", frames.string(), some_frames(damaged)));
  }
  if (problems.empty()) return keep;
  std::string what;
  for (const auto& p : problems) what += (what.empty() ? "" : "; ") + p;
  const std::string why = fmt::format("of the run before the checkpoint of frame {}, which a resume cannot make again",
                                      from);
  if (!force) {
    return Error{Error::Kind::invalid_input, "",
                 fmt::format("{} ({}): start a new run with --out, or add --force to resume without them", what, why)};
  }
  warn(fmt::format("{} ({}); resuming without them (--force)", what, why));
  return keep;
}

}  // namespace wisp
