// Controller::Step runs on the real-time path: it must never touch the heap. This binary
// replaces the global allocation functions with counting ones to prove it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "posture/posture_test_support.h"
#include "terrapod/baseline/fixed_tripod.h"
#include "terrapod/controller.h"

// GCC cannot see that the replaced operator new below is malloc-based, and warns on the pairs.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace terrapod {
namespace {

class StepAllocations : public ::testing::TestWithParam<std::string> {};

TEST_P(StepAllocations, StepNeverAllocates) {
  const RobotModel robot = testing::ShippedRobot(GetParam());
  Controller controller(robot, ControllerConfig{});
  std::mt19937 rng(1);
  const PostureCommand start = testing::RandomPosture(robot, 0.4, rng);
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  frame.q = start.q;
  const long before = g_allocations.load();
  for (int tick = 0; tick < 2000; ++tick) frame.q = controller.Step(frame, {}, 0.001).q;
  EXPECT_EQ(g_allocations.load() - before, 0);
  // the counter works: an allocation is seen
  int* probe = new int[10];
  volatile int* sink = probe;
  sink[0] = 1;
  delete[] probe;
  EXPECT_GT(g_allocations.load() - before, 0);
}

// The baseline has the same real-time contract.
TEST_P(StepAllocations, FixedTripodStepNeverAllocates) {
  const RobotModel robot = testing::ShippedRobot(GetParam());
  FixedTripod tripod(robot, FixedTripodConfig{});
  SensorFrame frame;
  frame.leg_count = robot.leg_count;
  frame.has_pitch = frame.has_roll = true;
  const long before = g_allocations.load();
  for (int tick = 0; tick < 2000; ++tick) {
    frame.pitch = 0.1 * std::sin(tick * 0.01);
    frame.q = tripod.Step(frame, DriveCommand{1.0, tick > 1000 ? 0.5 : 0.0}, 0.01).q;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, StepAllocations,
                         ::testing::ValuesIn(testing::ShippedRobotNames()));

}  // namespace
}  // namespace terrapod
