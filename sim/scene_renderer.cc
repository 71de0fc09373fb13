#include "sim/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace terrapod::sim {
namespace {

int GridPos(Corner c) {
  switch (c) {
    case Corner::kTopLeft:
      return mjGRID_TOPLEFT;
    case Corner::kTopRight:
      return mjGRID_TOPRIGHT;
    case Corner::kBottomLeft:
      return mjGRID_BOTTOMLEFT;
    case Corner::kBottomRight:
      return mjGRID_BOTTOMRIGHT;
  }
  return mjGRID_TOPLEFT;
}

// small pictures get small text, so that the overlay leaves room for the robot
int FontScale(int height) { return height < 400 ? mjFONTSCALE_50 : mjFONTSCALE_100; }

}  // namespace

SceneRenderer::SceneRenderer(const World& world, bool offscreen, int width, int height)
    : offscreen_(offscreen) {
  const mjModel* m = world.model();
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, 2000);

  // the offscreen buffer's size is read from the model: a copy carries the size asked for
  mjModel* sized = mj_copyModel(nullptr, m);
  if (offscreen) {
    sized->vis.global.offwidth = width;
    sized->vis.global.offheight = height;
    // the default 4096^2 shadow map costs a software renderer (Mesa under xvfb) a quarter of
    // its time per frame, for no difference visible at video sizes
    sized->vis.quality.shadowsize = 1024;
  }
  mjr_makeContext(sized, &context_, FontScale(offscreen ? height : 800));
  mj_deleteModel(sized);
  if (offscreen_) mjr_setBuffer(mjFB_OFFSCREEN, &context_);

  // follow the body from behind and a little to its left, at a few times the robot's radius
  // (its farthest foot from the body's centre, as released)
  const mjtNum* centre = world.data()->xpos + 3 * world.torso_body();
  double radius = 0.05;
  for (int i = 0; i < world.robot().leg_count; ++i) {
    const mjtNum* foot = world.data()->site_xpos + 3 * world.leg(i).foot_site;
    radius = std::max(radius, std::hypot(foot[0] - centre[0], foot[1] - centre[1]));
  }
  camera_.type = mjCAMERA_TRACKING;
  camera_.trackbodyid = world.torso_body();
  camera_.distance = 5.5 * radius;
  camera_.azimuth = 150;
  camera_.elevation = -25;
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::Draw(const World& world, int width, int height,
                         const std::vector<PlacedText>& texts) {
  // mjv_updateScene only reads the data; its signature is not const
  mjv_updateScene(world.model(), const_cast<mjData*>(world.data()), &option_, nullptr, &camera_,
                  mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &scene_, &context_);
  for (const PlacedText& t : texts) {
    mjr_overlay(mjFONT_NORMAL, GridPos(t.corner), viewport, t.text.labels.c_str(),
                t.text.values.c_str(), &context_);
  }
}

void SceneRenderer::ReadPixels(int width, int height, std::vector<unsigned char>& rgb) {
  const std::size_t row = 3 * static_cast<std::size_t>(width);
  rgb.resize(row * height);
  mjr_readPixels(rgb.data(), nullptr, mjrRect{0, 0, width, height}, &context_);
  // OpenGL's rows run bottom up
  std::vector<unsigned char> swap(row);
  for (int y = 0; y < height / 2; ++y) {
    unsigned char* a = rgb.data() + y * row;
    unsigned char* b = rgb.data() + (height - 1 - y) * row;
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
}

void SceneRenderer::MoveCamera(const World& world, int action, double dx, double dy) {
  mjv_moveCamera(world.model(), action, dx, dy, &scene_, &camera_);
}

}  // namespace terrapod::sim
