#include "sim/scene_renderer.h"

#include <algorithm>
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
  }
  mjr_makeContext(sized, &context_, FontScale(offscreen ? height : 800));
  mj_deleteModel(sized);
  if (offscreen_) mjr_setBuffer(mjFB_OFFSCREEN, &context_);

  // follow the body from behind and a little to its left, at a few body lengths
  const int g = world.torso_geom();
  const double body = 2 * std::max({m->geom_size[3 * g], m->geom_size[3 * g + 1], 0.05});
  camera_.type = mjCAMERA_TRACKING;
  camera_.trackbodyid = world.torso_body();
  camera_.distance = 4 * body;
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
