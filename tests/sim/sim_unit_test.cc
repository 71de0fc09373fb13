// Unit tests of the simulator's parts: the generated model, the servo model, the sensors and
// the metrics' geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "shipped_scenario.h"
#include "sim/mjcf_builder.h"
#include "sim/run_metrics.h"
#include "sim/sensor_model.h"
#include "sim/servo_model.h"
#include "sim/world.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/robot_file.h"
#include "terrapod/terrain/foot_support.h"

namespace terrapod::sim {
namespace {

Scenario FlatScenario(const std::string& robot) {
  Scenario s;
  s.name = "unit";
  s.robot_file = ResolveRobotPath(robot);
  return s;
}

TEST(StabilityMargin, IsTheDistanceToTheNearestEdgeInsideAndNegativeOutside) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  EXPECT_NEAR(StabilityMargin(square, {1, 1}), 1.0, 1e-12);
  EXPECT_NEAR(StabilityMargin(square, {0.5, 1}), 0.5, 1e-12);
  EXPECT_NEAR(StabilityMargin(square, {3, 1}), -1.0, 1e-12);
  EXPECT_NEAR(StabilityMargin({{0, 0}, {2, 0}}, {1, 1}), -1.0, 1e-12);  // two feet: a line
  EXPECT_NEAR(StabilityMargin({{0, 0}}, {0, 3}), -3.0, 1e-12);
  EXPECT_EQ(StabilityMargin({}, {0, 0}), -INFINITY);
}

TEST(World, ModelHasTheRobotFilesMassesAndJointRanges) {
  for (const char* name : {"genghis2", "hexapod3", "quadruped3"}) {
    const RobotModel robot = LoadRobotFile(ResolveRobotPath(name));
    const World world(robot, FlatScenario(name));
    const mjModel* m = world.model();
    EXPECT_NEAR(m->body_subtreemass[world.torso_body()], robot.TotalMass(), 1e-9) << name;
    for (int i = 0; i < robot.leg_count; ++i) {
      for (int j = 0; j < robot.legs[i].joint_count; ++j) {
        const int joint = mj_name2id(
            m, mjOBJ_JOINT, ("leg" + std::to_string(i) + "_joint" + std::to_string(j)).c_str());
        EXPECT_NEAR(m->jnt_range[2 * joint], robot.legs[i].joints[j].min_angle, 1e-9);
        EXPECT_NEAR(m->jnt_range[2 * joint + 1], robot.legs[i].joints[j].max_angle, 1e-9);
        const int servo = world.leg(i).actuator[j];
        EXPECT_NEAR(m->actuator_forcerange[2 * servo + 1], robot.legs[i].joints[j].max_torque,
                    1e-9);
      }
    }
  }
}

// Each leg joint's servo rotor inertia: the tuned 0.0005 kg m^2, scaled like a link's inertia
// for a robot smaller than those the defaults were tuned on; a robot file's own wins.
TEST(World, LegJointsGetTheArmatureTheRobotsSizeCallsFor) {
  auto armature = [](const RobotModel& robot) {
    const World world(robot, FlatScenario("hexapod3"));
    const mjModel* m = world.model();
    const int joint = mj_name2id(m, mjOBJ_JOINT, "leg0_joint1");
    return m->dof_armature[m->jnt_dofadr[joint]];
  };
  EXPECT_DOUBLE_EQ(armature(LoadRobotFile(ResolveRobotPath("hexapod3"))), kTunedArmature);
  EXPECT_DOUBLE_EQ(armature(LoadRobotFile(ResolveRobotPath("hexapod3-large"))), kTunedArmature);
  EXPECT_NEAR(armature(LoadRobotFile(ResolveRobotPath("hexapod3-small"))),
              kTunedArmature * std::pow(0.625, 5), 1e-12);
  RobotModel given = LoadRobotFile(ResolveRobotPath("hexapod3-small"));
  given.legs[0].joints[1].armature = 0.003;
  EXPECT_DOUBLE_EQ(armature(given), 0.003);
}

TEST(World, ReleasesTheRobotInItsReferencePostureAboveTheGround) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2"));
  World world(robot, FlatScenario("genghis2"));
  for (int i = 0; i < robot.leg_count; ++i) {
    const mjtNum* foot = world.data()->site_xpos + 3 * world.leg(i).foot_site;
    EXPECT_GT(foot[2], 0.0);
    EXPECT_LT(foot[2], 0.03);
  }
}

// Released over raised ground, no leg starts inside it: not the foot alone but every link
// clears the terrain, so the first physics step does not throw the robot off (a 2-joint leg
// raised onto a box by its foot alone swung its shin through the box's edge, and genghis2's
// step-under-leg test passed because MuJoCo then flung the robot off the box).
TEST(World, ReleasesEveryLegLinkClearOfRaisedGround) {
  for (const char* name :
       {"terrain-adaptation/step-under-leg-genghis2", "terrain-adaptation/step-under-leg-hexapod3",
        "terrain-adaptation/uneven-genghis2", "terrain-adaptation/uneven-hexapod3",
        "terrain-adaptation/box-push-genghis2", "experiments/rough-seed1-genghis2",
        "experiments/rough-4cm-seed2-hexapod3"}) {
    const Scenario scenario = LoadShippedScenario(name);
    const RobotModel robot = LoadRobotFile(scenario.robot_file);
    const World world(robot, scenario);
    const mjData* d = world.data();
    for (int c = 0; c < d->ncon; ++c) {
      for (int i = 0; i < robot.leg_count; ++i) {
        for (int j = 0; j < robot.legs[i].joint_count; ++j) {
          const int geom = world.leg(i).geom[j];
          EXPECT_FALSE(d->contact[c].geom1 == geom || d->contact[c].geom2 == geom)
              << name << ": leg " << i + 1 << " link " << j << " starts "
              << -d->contact[c].dist * 1000 << " mm into the ground";
        }
      }
    }
  }
}

// Soft ground made of tiles (a bog): the robot standing on it, the tiles under each foot sink
// under that foot's load, a good part of `sink` (a foot's share of the weight takes a tile all
// the way), and the tiles away from the feet stay level with the ground (they do not sag under
// their own weight either).
TEST(World, TilesOfSoftGroundSinkOnlyUnderTheFeet) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("hexapod3"));
  Scenario scenario = FlatScenario("hexapod3");
  TerrainFeature bog;
  bog.type = TerrainFeature::Type::kSoft;
  bog.center = Eigen::Vector2d(0, 0);
  bog.size = Eigen::Vector2d(0.8, 0.8);
  bog.sink = 0.03;
  bog.tile = 0.04;
  scenario.terrain = {bog};
  World world(robot, scenario);
  ServoModel servos(world);
  for (int s = 0; s < 1500; ++s) {  // land and settle
    servos.Slew(world);
    world.Step();
  }
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const auto& tiles = world.terrain().soft_patches();
  ASSERT_EQ(tiles.size(), 400u);
  constexpr double kNear = 0.02;                      // m: a foot's radius and more
  std::vector<double> deepest(robot.leg_count, 0.0);  // per foot, of the tiles it stands on
  for (int k = 0; k < static_cast<int>(tiles.size()); ++k) {
    const std::string name = "soft" + std::to_string(k) + "_slide";
    const int joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    ASSERT_GE(joint, 0) << name;
    const double depth = -d->qpos[m->jnt_qposadr[joint]];
    bool near_a_foot = false;
    for (int i = 0; i < robot.leg_count; ++i) {
      const mjtNum* f = d->site_xpos + 3 * world.leg(i).foot_site;
      // how far the foot is outside the tile (0 on it)
      const Eigen::Vector2d out =
          ((Eigen::Vector2d(f[0], f[1]) - tiles[k].center).cwiseAbs() - tiles[k].size / 2)
              .cwiseMax(0.0);
      if (out.norm() < kNear) near_a_foot = true;
      if (out.norm() == 0.0) deepest[i] = std::max(deepest[i], depth);
    }
    if (!near_a_foot) EXPECT_LT(depth, 0.001) << name;
  }
  for (int i = 0; i < robot.leg_count; ++i) {
    EXPECT_GT(deepest[i], 0.3 * bog.sink) << "the tile under foot " << i + 1;
  }
}

// A world too large for its height field (here a hole 10 km away) is an input error naming the
// scenario's terrain, not a failed allocation; 60 m by 60 m at 2 cm is still built.
TEST(World, AWorldTooLargeForItsHeightFieldIsAnInputError) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2"));
  Scenario scenario = FlatScenario("genghis2");
  scenario.file = "far.yaml";
  TerrainFeature hole;
  hole.type = TerrainFeature::Type::kHole;
  hole.center = Eigen::Vector2d(1e4, 0);
  hole.size = Eigen::Vector2d(0.1, 0.1);
  hole.depth = 0.05;
  scenario.terrain = {hole};
  try {
    World world(robot, scenario);
    ADD_FAILURE() << "built a world 10 km long";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("far.yaml: terrain: expected ", 0), 0u) << e.what();
  }
  TerrainFeature box;
  box.type = TerrainFeature::Type::kBox;
  box.center = Eigen::Vector2d(0, 0);
  box.size = Eigen::Vector2d(60, 60);
  box.height = 0.01;
  scenario.terrain = {box};
  EXPECT_NO_THROW(World(robot, scenario));
}

// Commanded Rule 1: a tick counts when two ring neighbours are both in the air for a step,
// whatever the feet touch; two legs apart on the ring may step together. Counted once the
// release is over.
TEST(MetricsRecorder, CountsTwoNeighboursSteppingTogetherAsACommandedRule1Violation) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2"));
  Scenario scenario = FlatScenario("genghis2");
  scenario.levels.movement = true;
  const World world(robot, scenario);
  MetricsRecorder recorder(world, scenario);
  ControllerState state;
  const auto& ring = robot.neighbour_ring;
  state.terrain.legs[ring[0]].stepping = true;
  state.terrain.legs[ring[1]].stepping = true;
  recorder.Record(world, state, 0.5);  // still the release: not counted
  EXPECT_EQ(recorder.metrics().rule1_commanded_violations, 0);
  recorder.Record(world, state, kReleaseTimeout + 0.01);
  EXPECT_EQ(recorder.metrics().rule1_commanded_violations, 1);
  state.terrain.legs[ring[1]].stepping = false;
  state.terrain.legs[ring[2]].stepping = true;  // ring[0] and ring[2] are not neighbours
  recorder.Record(world, state, kReleaseTimeout + 0.02);
  EXPECT_EQ(recorder.metrics().rule1_commanded_violations, 1);
  state.terrain.legs[ring[robot.leg_count - 1]].stepping = true;  // ring[0]'s other neighbour
  recorder.Record(world, state, kReleaseTimeout + 0.03);
  EXPECT_EQ(recorder.metrics().rule1_commanded_violations, 2);
  // down on a foothold that failed its trial, not lifted back yet: not in the air
  state.terrain.legs[ring[0]].awaits_lift_back = true;
  recorder.Record(world, state, kReleaseTimeout + 0.04);
  EXPECT_EQ(recorder.metrics().rule1_commanded_violations, 2);
}

// The height of the ground under (x, y), found by a ray straight down from 2 m up; the robot's
// own geoms (group 0, 1) are not hit, only the terrain's (group 2).
double GroundUnder(const World& world, double x, double y) {
  const mjtNum from[3] = {x, y, 2.0}, down[3] = {0, 0, -1};
  const mjtByte groups[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  int geom = -1;
  const mjtNum distance = mj_ray(world.model(), world.data(), from, down, groups, 1, -1, &geom);
  return distance < 0 ? -1e9 : 2.0 - distance;
}

// The height field covers the features and the start with a margin; beyond it the ground goes
// on at the height the terrain has there, so a robot walking farther than the field reaches
// (a long run on flat ground, a turn away from a cliff) does not walk off the edge of the world.
TEST(World, TheGroundGoesOnBeyondTheHeightField) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("hexapod3"));
  {
    const World world(robot, FlatScenario("hexapod3"));
    const auto& b = world.hfield().bounds;
    for (const auto& [x, y] : {std::pair{b.x_max + 3, 0.0},
                               {b.x_min - 3, 0.0},
                               {0.0, b.y_max + 3},
                               {0.0, b.y_min - 3},
                               {b.x_max + 3, b.y_max + 3}}) {
      EXPECT_NEAR(GroundUnder(world, x, y), 0.0, 1e-6) << "flat, at " << x << ", " << y;
    }
  }
  Scenario step = FlatScenario("hexapod3");
  TerrainFeature up;
  up.type = TerrainFeature::Type::kStep;
  up.x = 0.35;
  up.height = 0.10;
  step.terrain = {up};
  const World world(robot, step);
  const auto& b = world.hfield().bounds;
  ASSERT_GT(b.x_max, 1.0);
  EXPECT_NEAR(GroundUnder(world, b.x_max + 3, 0.0), 0.10, 1e-3) << "on top of the step, ahead";
  EXPECT_NEAR(GroundUnder(world, b.x_min - 3, 0.0), 0.0, 1e-3) << "below it, behind";
  // beside the field the ground follows the step along x
  EXPECT_NEAR(GroundUnder(world, 0.0, b.y_max + 3), 0.0, 1e-3);
  EXPECT_NEAR(GroundUnder(world, 1.0, b.y_max + 3), 0.10, 1e-3);
  EXPECT_NEAR(GroundUnder(world, 1.0, b.y_min - 3), 0.10, 1e-3);
  // and beyond a cliff the ground stays kCliffDepth down, as the terrain has it
  Scenario cliff = FlatScenario("hexapod3");
  TerrainFeature edge;
  edge.type = TerrainFeature::Type::kCliff;
  edge.x = 0.35;
  cliff.terrain = {edge};
  const World over(robot, cliff);
  EXPECT_NEAR(GroundUnder(over, over.hfield().bounds.x_max + 3, 0.0), -kCliffDepth, 1e-3);
  EXPECT_NEAR(GroundUnder(over, 1.0, over.hfield().bounds.y_max + 3), -kCliffDepth, 1e-3);
  EXPECT_NEAR(GroundUnder(over, 0.0, over.hfield().bounds.y_max + 3), 0.0, 1e-3);
}

// The renderer scales its near clipping plane with the model's extent: the skirts, 50 m out,
// must not count in it, or the camera (about a metre from the body) clips the robot away.
TEST(World, TheRenderersNearPlaneLeavesTheRobotInView) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2"));
  Scenario rough = FlatScenario("genghis2");
  TerrainFeature patch;
  patch.type = TerrainFeature::Type::kRough;
  patch.x_range = {0.2, 2.0};
  patch.amplitude = 0.02;
  patch.cell = 0.05;
  rough.terrain = {patch};
  for (const Scenario& scenario : {FlatScenario("genghis2"), rough}) {
    const World world(robot, scenario);
    const mjModel* m = world.model();
    EXPECT_LT(m->vis.map.znear * m->stat.extent, 0.1);  // m
    EXPECT_GT(m->vis.map.zfar * m->stat.extent, 10.0);  // m: the field stays in view
  }
}

TEST(ServoModel, SlewsNoFasterThanTheServoSpeedLimit) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2"));
  World world(robot, FlatScenario("genghis2"));
  ServoModel servos(world);
  JointTargets far;
  far.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) {
    far.q[i] = robot.legs[i].q_reference;
    far.q[i][0] = robot.legs[i].joints[0].max_angle;
  }
  servos.SetTargets(far);
  const double dt = world.model()->opt.timestep;
  const double before = world.data()->ctrl[world.leg(0).actuator[0]];
  servos.Slew(world);
  const double after = world.data()->ctrl[world.leg(0).actuator[0]];
  EXPECT_NEAR(after - before, robot.legs[0].joints[0].max_speed * dt, 1e-12);
  EXPECT_TRUE(servos.Moving(0, 0));
  for (int s = 0; s < 2000; ++s) servos.Slew(world);
  EXPECT_NEAR(world.data()->ctrl[world.leg(0).actuator[0]], robot.legs[0].joints[0].max_angle,
              1e-12);
  EXPECT_FALSE(servos.Moving(0, 0));
}

TEST(SensorModel, GenghisLoadsAreValidOnlyWhileTheJointIsStill) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2"));
  World world(robot, FlatScenario("genghis2"));
  ServoModel servos(world);
  SensorModel sensors(world, Faults{}, 1);
  for (int s = 0; s < 1500; ++s) {  // land and settle
    servos.Slew(world);
    world.Step();
  }
  SensorFrame frame = sensors.Read(world, servos);
  EXPECT_FALSE(frame.has_foot_contacts);
  EXPECT_TRUE(frame.load_valid[0][1]);
  EXPECT_GT(std::abs(frame.load[0][1]), 0.05);  // the pitch servo carries the body
  JointTargets moved;
  moved.leg_count = robot.leg_count;
  for (int i = 0; i < robot.leg_count; ++i) moved.q[i] = robot.legs[i].q_reference;
  moved.q[0][1] += 0.3;
  servos.SetTargets(moved);
  servos.Slew(world);
  world.Step();
  frame = sensors.Read(world, servos);
  EXPECT_FALSE(frame.load_valid[0][1]);
  EXPECT_TRUE(frame.load_valid[1][1]);
}

TEST(SensorModel, FootSwitchesFeelTheGroundAndMissedDetectionsFollowTheRate) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2-contacts"));
  World world(robot, FlatScenario("genghis2-contacts"));
  ServoModel servos(world);
  SensorModel exact(world, Faults{}, 1);
  SensorModel faulty(world, Faults{0.25, 0.0, 0.0}, 1);
  EXPECT_FALSE(exact.Read(world, servos).foot_contact[0]);  // released above the ground
  for (int s = 0; s < 1500; ++s) {
    servos.Slew(world);
    world.Step();
  }
  for (int i = 0; i < robot.leg_count; ++i) EXPECT_TRUE(exact.Read(world, servos).foot_contact[i]);
  int missed = 0, reads = 0;
  for (int k = 0; k < 2000; ++k) {
    const SensorFrame f = faulty.Read(world, servos);
    for (int i = 0; i < robot.leg_count; ++i, ++reads) missed += !f.foot_contact[i];
  }
  EXPECT_NEAR(static_cast<double>(missed) / reads, 0.25, 0.02);
}

TEST(SensorModel, InclinometerReadsTheBodyPitch) {
  const RobotModel robot = LoadRobotFile(ResolveRobotPath("genghis2"));
  World world(robot, FlatScenario("genghis2"));
  ServoModel servos(world);
  SensorModel sensors(world, Faults{}, 1);
  // turn the free body nose down by 0.2 rad about y
  mjtNum* quat = world.data()->qpos + 3;
  quat[0] = std::cos(0.1);
  quat[1] = 0;
  quat[2] = std::sin(0.1);
  quat[3] = 0;
  mj_forward(world.model(), world.data());
  const SensorFrame frame = sensors.Read(world, servos);
  EXPECT_TRUE(frame.has_pitch);
  EXPECT_FALSE(frame.has_roll);
  EXPECT_NEAR(frame.pitch, 0.2, 1e-9);
}

TEST(SensorModel, ALegHeldInTheAirReadsNoSupportOnceItsOwnWeightIsTakenOut) {
  // the body is held 0.3 m up (a hand's force carries the robot's weight, and its free joint
  // is reset every step) with the servos at the reference: every foot hangs, and the estimated
  // ground force must be near zero, far below the support threshold, although the servos carry
  // the links' weight
  for (const char* name : {"genghis2", "hexapod3", "quadruped3"}) {
    const RobotModel robot = LoadRobotFile(ResolveRobotPath(name));
    World world(robot, FlatScenario(name));
    ServoModel servos(world);
    SensorModel sensors(world, Faults{}, 1);
    const double share = robot.TotalMass() * 9.81 / robot.leg_count;
    mjData* d = world.data();
    d->qpos[2] += 0.3;
    const std::vector<mjtNum> held(d->qpos, d->qpos + 7);
    d->xfrc_applied[6 * world.torso_body() + 2] = robot.TotalMass() * 9.81;
    for (int s = 0; s < 500; ++s) {
      servos.Slew(world);
      world.Step();
      std::copy(held.begin(), held.end(), d->qpos);
      for (int k = 0; k < 6; ++k) d->qvel[k] = 0;
    }
    const SensorFrame frame = sensors.Read(world, servos);
    for (int i = 0; i < robot.leg_count; ++i) {
      const SupportReading r = ReadSupport(robot.legs[i], frame.q[i], frame.load[i],
                                           frame.load_valid[i], false, false, 0.3 * share);
      ASSERT_NE(r.support, Support::kUnknown) << name << " leg " << i;
      EXPECT_EQ(r.support, Support::kUnloaded) << name << " leg " << i;
      EXPECT_LT(std::abs(r.vertical_force), 0.05 * share) << name << " leg " << i;
    }
  }
}

}  // namespace
}  // namespace terrapod::sim
