#pragma once
// Mouse and keyboard on the 3D view. ImGui sees every event first: when it
// wants the mouse or the keyboard (a drag on a slider, typing a path), the
// camera and the shortcuts leave them alone.

#include "viewer/camera.h"

namespace wisp::viewer {

struct KeyActions {
  bool play_pause = false;   // space
  bool step = false;         // S
  bool reset = false;        // R
  bool frame_smoke = false;  // F
  bool screenshot = false;   // P
};

KeyActions read_keys();
// Left drag orbits, right or middle drag pans, the wheel zooms. `scale`:
// framebuffer pixels per window pixel (the mouse moves in window pixels).
// True when the camera moved.
bool drive_camera(OrbitCamera& camera, const Viewport& viewport, float scale);

}  // namespace wisp::viewer
