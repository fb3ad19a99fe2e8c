#pragma once
// Pictures of the whole window (3D view and panel) as PNG files.

#include <string>

#include "wisp/error.h"

namespace wisp::viewer {

// Reads the default framebuffer as it is drawn now (before the buffers are
// swapped) and writes it to `path` atomically.
Status save_screenshot(const std::string& path, int fb_width, int fb_height);
// "<folder>/<stem>NNN.png" for the first NNN (from 0, `digits` wide) not
// yet taken.
std::string next_free_name(const std::string& folder, const std::string& stem, int digits);

}  // namespace wisp::viewer
