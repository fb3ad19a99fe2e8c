#pragma once
// Mouse and keyboard on the 3D view. ImGui sees every event first: when it
// wants the mouse or the keyboard (a drag on a slider, typing a path), the
// camera and the shortcuts leave them alone.

#include "viewer/camera.h"

struct GLFWwindow;

namespace wisp::viewer {

struct KeyActions {
  bool play_pause = false;   // space
  bool step = false;         // S
  bool reset = false;        // R
  bool frame_smoke = false;  // F
  bool screenshot = false;   // P
};

// Queues the window's key presses and mouse drags as they arrive, so that a
// key tapped or a drag made between two slow frames (500k particles draw at
// a few frames a second in software) still counts; the events then go on to
// ImGui. Call after the GUI is set up on the window.
void queue_input(GLFWwindow* window);
// The shortcuts pressed since the last call.
KeyActions read_keys();
// Left drag orbits, right or middle drag pans (a drag that began over the
// 3D view, made since the last call), the wheel zooms. `scale`: framebuffer
// pixels per window pixel (the mouse moves in window pixels). True when the
// camera moved.
bool drive_camera(OrbitCamera& camera, const Viewport& viewport, float scale);

}  // namespace wisp::viewer
