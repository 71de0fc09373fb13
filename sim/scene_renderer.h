// Draws a World with MuJoCo's renderer (mjv_ scene, mjr_ context): the robot on its terrain,
// seen by a camera that follows the body, with text blocks over the picture. Needs a current
// OpenGL context (a GlWindow); draws into the window or into the offscreen buffer, from which
// the pixels can be read back.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "sim/overlay_text.h"
#include "sim/world.h"

namespace terrapod::sim {

// Where a text block goes.
enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

struct PlacedText {
  Corner corner;
  OverlayBlock text;
};

class SceneRenderer {
 public:
  // `offscreen` sizes the offscreen buffer to width x height and draws there; otherwise draws
  // into the window. The camera starts behind the robot, a little to its left, looking down.
  SceneRenderer(const World& world, bool offscreen, int width, int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws the world's current state into a viewport of width x height pixels.
  void Draw(const World& world, int width, int height, const std::vector<PlacedText>& texts);
  // The pixels of the last Draw, RGB, top row first (the offscreen buffer, or the window's back
  // buffer before it is swapped).
  void ReadPixels(int width, int height, std::vector<unsigned char>& rgb);

  // Camera moves from the mouse: `action` is an mjtMouse, dx and dy relative to the window size.
  void MoveCamera(const World& world, int action, double dx, double dy);

 private:
  mjvCamera camera_;
  mjvOption option_;
  mjvScene scene_;
  mjrContext context_;
  bool offscreen_;
};

}  // namespace terrapod::sim
