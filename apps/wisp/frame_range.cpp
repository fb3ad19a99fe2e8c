#include "frame_range.h"

#include <limits>
#include <optional>

#include <fmt/format.h>

namespace wisp::cli {

Expected<std::pair<int, int>> frame_range(const std::string& text) {
  if (text.empty()) return std::pair{0, std::numeric_limits<int>::max()};
  const auto colon = text.find(':');
  auto number = [&](const std::string& s, int def) -> std::optional<int> {
    if (s.empty()) return def;
    if (s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9) return std::nullopt;
    return std::stoi(s);
  };
  const auto a = number(colon == std::string::npos ? text : text.substr(0, colon), 0);
  const auto b = colon == std::string::npos ? a : number(text.substr(colon + 1), std::numeric_limits<int>::max());
  if (!a || !b || *b < *a) {
    return Error{Error::Kind::invalid_input, "--frames",
                 fmt::format("expected A:B (frame numbers, inclusive, A <= B; A: and :B leave one end open) "
                             "or one frame number; got \"{}\"", text)};
  }
  return std::pair{*a, *b};
}

}  // namespace wisp::cli
