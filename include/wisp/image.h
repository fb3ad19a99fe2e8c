#pragma once
// The one image type and PNG writer of every picture wisp makes: renders,
// previews and the viewer's screenshots.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "wisp/error.h"
#include "wisp/vec3.h"

namespace wisp {

// Linear RGB radiance, row-major from the top-left pixel, 3 floats a pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;
  Vec3 at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  // The pixel's three floats, or null outside the image.
  float* pixel(int x, int y) {
    if (x < 0 || y < 0 || x >= width || y >= height) return nullptr;
    return &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
  }
};

// How an image's linear values become 8-bit levels.
enum class ToneMap : uint8_t {
  // Renders: the identity up to 0.8 (so colours the scene names come out as
  // named), a soft shoulder above it, then the sRGB curve; the PNG says sRGB.
  srgb,
  // Previews: 1 - exp(-1.6 v), so dense smoke saturates gracefully; no
  // transfer curve, so the PNG makes no colour-space claim.
  preview,
};

std::vector<uint8_t> to_rgb8(const Image& image, ToneMap tone);
// to_rgb8(image, ToneMap::srgb).
std::vector<uint8_t> to_srgb8(const Image& image);
// A PNG (8-bit RGB, no alpha) of width x height pixels, 3 bytes each,
// row-major; `srgb` adds the chunk that says the levels are sRGB. Empty when
// the sizes disagree or encoding fails.
std::string encode_png(int width, int height, std::span<const uint8_t> rgb8, bool srgb = true);
std::string encode_png(const Image& image, ToneMap tone = ToneMap::srgb);
// encode_png(image, tone), written atomically (wisp/io.h's write_file_atomic).
Status write_png(const std::string& path, const Image& image, ToneMap tone = ToneMap::srgb);

// Decodes an 8-bit RGB or RGBA PNG to RGB bytes (for tests and tools).
struct Rgb8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};
Expected<Rgb8> decode_png(const std::string& bytes);

}  // namespace wisp
