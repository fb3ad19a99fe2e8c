// Linear images to 8-bit PNGs (wisp/image.h).
//
// Renders' tone map: the identity up to k = 0.8, then a shoulder, per channel:
//   y = k + (1 - k) u / (1 + u),  u = (x - k) / (1 - k),
// Reinhard's curve on the excess, meeting the line with the same slope and
// approaching 1 slowly (2 maps to 0.97, 8 to 0.995).
// A tone curve over the whole range would also dim the background and the
// colours the scene names; this one leaves everything below the knee as
// given and only keeps lit smoke from clipping flat. Then the sRGB transfer
// curve (IEC 61966-2-1), rounded to the nearest of 256 levels.
//
// Previews' tone map: 1 - exp(-1.6 v), rounded, with no transfer curve: a
// glance at the particles, where dense smoke should saturate softly.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>

#include "wisp/image.h"
#include "wisp/io.h"

namespace wisp {
namespace {

constexpr float kKnee = 0.8f;

float tone(float x) {
  if (!(x > 0)) return 0;  // NaN and negatives alike
  if (x <= kKnee) return x;
  const float u = (x - kKnee) / (1.0f - kKnee);
  return kKnee + (1.0f - kKnee) * u / (1.0f + u);
}

uint8_t srgb8(float linear) {
  const float c = std::clamp(tone(linear), 0.0f, 1.0f);
  const float v = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

uint8_t preview8(float linear) {
  const float mapped = 1.0f - std::exp(-1.6f * linear);
  return static_cast<uint8_t>(std::lround(std::clamp(mapped, 0.0f, 1.0f) * 255.0f));
}

void append_to_string(png_structp png, png_bytep data, png_size_t len) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), len);
}

}  // namespace

std::vector<uint8_t> to_rgb8(const Image& image, ToneMap tone) {
  std::vector<uint8_t> out(image.rgb.size());
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    out[i] = tone == ToneMap::srgb ? srgb8(image.rgb[i]) : preview8(image.rgb[i]);
  }
  return out;
}

std::vector<uint8_t> to_srgb8(const Image& image) { return to_rgb8(image, ToneMap::srgb); }

std::string encode_png(int width, int height, std::span<const uint8_t> rgb8, bool srgb) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
  if (width <= 0 || height <= 0 || rgb8.size() != row_bytes * static_cast<std::size_t>(height)) return {};
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return {};
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return {};
  }
  png_set_write_fn(png, &out, append_to_string, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    // libpng takes a non-const row pointer but only reads it.
    png_write_row(png, const_cast<png_bytep>(rgb8.data() + static_cast<std::size_t>(y) * row_bytes));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string encode_png(const Image& image, ToneMap tone) {
  const std::vector<uint8_t> rgb = to_rgb8(image, tone);
  return encode_png(image.width, image.height, rgb, tone == ToneMap::srgb);
}

Status write_png(const std::string& path, const Image& image, ToneMap tone) {
  const std::string png = encode_png(image, tone);
  if (png.empty()) return Error{Error::Kind::io, path, "PNG encoding failed"};
  return write_file_atomic(path, png);
}

Expected<Rgb8> decode_png(const std::string& bytes) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&img, bytes.data(), bytes.size()) == 0) {
    return Error{Error::Kind::invalid_input, "", std::string("not a PNG: ") + img.message};
  }
  img.format = PNG_FORMAT_RGB;
  Rgb8 out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr) == 0) {
    const std::string why = img.message;
    png_image_free(&img);
    return Error{Error::Kind::invalid_input, "", "damaged PNG: " + why};
  }
  return out;
}

}  // namespace wisp
