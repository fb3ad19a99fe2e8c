#pragma once
// Line and token reading shared by the text mesh formats (OBJ, ASCII STL).

#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

namespace wisp {

// Splits text into lines (LF or CRLF) and each line into tokens separated by
// blanks; a '#' starts a comment to the end of the line.
class TextLines {
 public:
  explicit TextLines(std::string_view text) : text_(text) {}
  // The next line's tokens; false at the end of the text.
  bool next(std::vector<std::string_view>& tokens) {
    if (at_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', at_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view line = text_.substr(at_, end - at_);
    at_ = end + 1;
    ++line_;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    tokens.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_blank(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !is_blank(line[j])) ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
    return true;
  }
  // 1-based number of the line next() returned last.
  std::size_t line() const { return line_; }

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t line_ = 0;
};

// The whole token as a finite float.
inline bool parse_finite(std::string_view token, float& out) {
  const char* first = token.data();
  if (!token.empty() && token[0] == '+') {  // from_chars takes no leading '+'
    ++first;
    if (first != token.data() + token.size() && *first == '-') return false;
  }
  const auto [end, ec] = std::from_chars(first, token.data() + token.size(), out);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(out);
}

}  // namespace wisp
