#include "viewer/screenshot.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "viewer/gl_util.h"
#include "wisp/io.h"
#include "wisp/render.h"

namespace wisp::viewer {

Status save_screenshot(const std::string& path, int fb_width, int fb_height) {
  const auto w = static_cast<std::size_t>(std::max(fb_width, 1)), h = static_cast<std::size_t>(std::max(fb_height, 1));
  std::vector<uint8_t> pixels(w * h * 3), flipped(w * h * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h), GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  if (auto e = gl_check("reading the window's pixels")) return Error{Error::Kind::io, path, e->message};
  // GL's rows run bottom up; an image's top down.
  for (std::size_t y = 0; y < h; ++y) {
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * w * 3), w * 3,
                flipped.begin() + static_cast<std::ptrdiff_t>(y * w * 3));
  }
  const std::string png = encode_png(static_cast<int>(w), static_cast<int>(h), flipped);
  if (png.empty()) return Error{Error::Kind::io, path, "PNG encoding failed"};
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) return Error{Error::Kind::io, parent.string(), fmt::format("cannot create folder: {}", ec.message())};
  }
  return write_file_atomic(path, png);
}

std::string next_free_name(const std::string& folder, const std::string& stem, int digits) {
  const std::filesystem::path dir = folder.empty() ? "." : folder;
  for (int k = 0;; ++k) {
    const auto p = dir / fmt::format("{}{:0{}}.png", stem, k, digits);
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) return p.string();
  }
}

}  // namespace wisp::viewer
