#include "io/input_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace wisp {

Expected<std::string> read_input_file(const std::string& path, std::string_view kind, std::string_view folder_hint,
                                      std::size_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{Error::Kind::invalid_input, path, fmt::format("no such {}", kind)};
  if (std::filesystem::is_directory(path, ec)) {
    return Error{Error::Kind::invalid_input, path, fmt::format("is a folder, expected {}", folder_hint)};
  }
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > max_bytes) {
    return Error{Error::Kind::invalid_input, path,
                 fmt::format("is {:.1f} MB; a {} is at most {} MB", static_cast<double>(size) / 1048576.0, kind,
                             max_bytes >> 20)};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Error::Kind::invalid_input, path, "cannot be read (permissions?)"};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace wisp
