#pragma once
// Where things are in the viewer's window and the colour behind the scene:
// shared by the renderer and the headless test, which checks that the smoke
// covers the pixels its particles project to and nothing else does.

#include <algorithm>

#include "viewer/camera.h"

namespace wisp::viewer {

constexpr int kPanelWidth = 380;  // px (window coordinates), the parameter panel along the left edge

// The flat colour the 3D view is cleared to (sRGB, 0..255).
struct Rgb8 {
  unsigned char r, g, b;
};
constexpr Rgb8 kBackground{26, 28, 34};

// The 3D view: the framebuffer right of the panel. `scale` is framebuffer
// pixels per window pixel (above 1 on high-density screens).
inline Viewport scene_viewport(int fb_width, int fb_height, float scale) {
  const int panel = std::min(static_cast<int>(static_cast<float>(kPanelWidth) * scale), fb_width - 1);
  return Viewport{panel, 0, std::max(fb_width - panel, 1), std::max(fb_height, 1)};
}

}  // namespace wisp::viewer
