#include "sim/mjcf_builder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "terrapod/io/input_error.h"
#include "terrapod/model/leg_kinematics.h"
#include "terrapod/model/range_sensors.h"
#include "terrapod/size_scaling.h"

namespace terrapod::sim {

double JointArmature(const RobotModel& robot, const JointModel& joint) {
  return joint.armature > 0.0 ? joint.armature
                              : kTunedArmature * std::pow(std::min(1.0, SizeScale(robot)), 5);
}

namespace {

constexpr double kGravity = 9.81;
// A leg released over higher ground is raised this much at a time until its links clear it (m),
// at most this many times (2 m: more than any leg reaches).
constexpr double kRaiseStep = 0.005;
constexpr int kMaxRaiseSteps = 400;
// m between the link points checked, and how far each must clear the ground: as far as they
// are apart, or an edge between two of them can reach into the capsule (at 2 mm a box's edge
// came 0.13 mm into a shin)
constexpr double kClearanceSpacing = 0.005;
constexpr double kLinkClearance = 0.005;
constexpr double kAbyssFloor = -kCliffDepth - 0.5;  // catches whatever falls off the terrain
constexpr double kSkirt = 50.0;       // m the ground goes on beyond the height field, every way
constexpr double kSkirtStep = 0.005;  // m: edge heights this close share one skirt box

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}
std::string Vec(const Vec3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }
std::string Vec(double a, double b, double c) { return Num(a) + " " + Num(b) + " " + Num(c); }
// quaternion of a turn about z
std::string YawQuat(double yaw) {
  return Num(std::cos(yaw / 2)) + " 0 0 " + Num(std::sin(yaw / 2));
}
// quaternion turning the z axis onto `dir` (sites of rangefinders look along their z)
std::string QuatZTo(Vec3 dir) {
  dir.normalize();
  const Vec3 axis = Vec3::UnitZ().cross(dir);
  const double s = axis.norm(), c = dir.z();
  if (s < 1e-12) return c > 0 ? "1 0 0 0" : "0 1 0 0";
  const double angle = std::atan2(s, c);
  const Vec3 a = axis / s * std::sin(angle / 2);
  return Num(std::cos(angle / 2)) + " " + Vec(a);
}

double ServoStiffness(const JointModel& joint) { return joint.max_torque / kServoSaturationAngle; }

void WriteLeg(std::ostringstream& x, const RobotModel& robot, int i) {
  const LegModel& leg = robot.legs[i];
  std::string indent = "      ";
  x << indent << "<body name=\"leg" << i << "_link0\" pos=\"" << Vec(leg.p_BM) << "\" quat=\""
    << YawQuat(leg.mount_yaw) << "\">\n";
  for (int j = 0; j < leg.joint_count; ++j) {
    const JointModel& joint = leg.joints[j];
    const LinkModel& link = leg.links[j];
    const std::string in = indent + std::string(2 * j + 2, ' ');
    if (j > 0) {
      x << in.substr(2) << "<body name=\"leg" << i << "_link" << j << "\" pos=\""
        << Num(leg.links[j - 1].length) << " 0 0\">\n";
    }
    x << in << "<joint name=\"leg" << i << "_joint" << j << "\" type=\"hinge\" axis=\""
      << Vec(joint.axis) << "\" range=\"" << Num(joint.min_angle) << " " << Num(joint.max_angle)
      << "\" damping=\"" << Num(ServoStiffness(joint) * kServoDampingTime) << "\" armature=\""
      << Num(JointArmature(robot, joint)) << "\"/>\n";
    x << in << "<inertial pos=\"" << Num(link.length / 2) << " 0 0\" mass=\""
      << Num(link.inertial.mass) << "\" diaginertia=\"" << Vec(link.inertial.inertia_diag)
      << "\"/>\n";
    x << in << "<geom name=\"leg" << i << "_geom" << j << "\" type=\"capsule\" fromto=\"0 0 0 "
      << Num(link.length) << " 0 0\" size=\"" << Num(link.radius)
      << "\" contype=\"4\" conaffinity=\"" << (j == leg.joint_count - 1 ? 13 : 5)  // 8: skirts
      << "\" condim=\"3\"/>\n";
    if (j == leg.joint_count - 1) {
      x << in << "<site name=\"leg" << i << "_foot\" pos=\"" << Num(link.length)
        << " 0 0\" type=\"sphere\" size=\"" << Num(1.8 * link.radius) << "\"/>\n";
    }
  }
  for (int j = leg.joint_count - 1; j >= 0; --j) {
    x << indent << std::string(2 * j, ' ') << "</body>\n";
  }
}

void WriteBodySensorsSites(std::ostringstream& x, const RobotModel& robot) {
  const Vec3 h = robot.body.size / 2;
  const SensorSuite& s = robot.sensors;
  if (s.body_contacts) {
    // three segments of the underside, and the front face
    for (int k = 0; k < 3; ++k) {
      const double cx = -h.x() + (2 * k + 1) * h.x() / 3;
      x << "      <site name=\"belly" << k << "\" type=\"box\" pos=\"" << Vec(cx, 0, -h.z())
        << "\" size=\"" << Vec(h.x() / 3, h.y(), 0.006) << "\"/>\n";
    }
    x << "      <site name=\"bumper\" type=\"box\" pos=\"" << Vec(h.x(), 0, 0) << "\" size=\""
      << Vec(0.006, h.y(), h.z()) << "\"/>\n";
  }
  if (s.whiskers) {
    for (int side : {1, -1}) {
      // from the front corners, ahead and a little outward and down
      x << "      <site name=\"whisker_" << (side > 0 ? "left" : "right") << "\" pos=\""
        << Vec(h.x() + 0.005, side * h.y() * 0.8, -h.z() / 2) << "\" quat=\""
        << QuatZTo(Vec3(1.0, side * 0.35, -0.15)) << "\" size=\"0.003\"/>\n";
    }
  }
  // infrared range sensors: two looking ahead, two looking down ahead (for drops)
  for (int k = 0; k < s.range_sensors; ++k) {
    const RangeSensorMount mount = RangeSensor(robot.body, k);
    x << "      <site name=\"ir" << k << "_site\" pos=\"" << Vec(mount.p_B) << "\" quat=\""
      << QuatZTo(mount.direction_B) << "\" size=\"0.003\"/>\n";
  }
}

// The ground beyond the height field, as boxes carrying its edge heights outward, so a robot
// that walks farther than the field reaches does not fall off the world. Every bounded feature
// lies inside the field with a margin, so out there the ground changes only along x, with the
// features that span all y: one box on each x side, and on each y side a box per run of equal
// height along the edge (a step, a ditch; a slope in 5 mm steps). They collide (bit 8) with
// the feet's links and the body only: every box is tested against every geom it may touch at
// every step, which costs, and out there the ground is met by feet or the belly.
void WriteSkirts(std::ostringstream& x, const HfieldLayout& hf) {
  const auto& b = hf.bounds;
  const auto box = [&x](double x0, double x1, double y0, double y1, double top) {
    if (top <= kAbyssFloor + 1e-3) return;  // the abyss floor is there already
    x << "    <geom type=\"box\" group=\"2\" pos=\""
      << Vec((x0 + x1) / 2, (y0 + y1) / 2, (top + kAbyssFloor) / 2) << "\" size=\""
      << Vec((x1 - x0) / 2, (y1 - y0) / 2, (top - kAbyssFloor) / 2)
      << "\" contype=\"8\" conaffinity=\"0\" rgba=\"0.55 0.5 0.42 1\"/>\n";
  };
  const auto height = [&hf](int row, int col) {
    return static_cast<double>(hf.heights[static_cast<std::size_t>(row) * hf.cols + col]);
  };
  const int middle = hf.rows / 2;
  box(b.x_min - kSkirt, b.x_min, b.y_min - kSkirt, b.y_max + kSkirt, height(middle, 0));
  box(b.x_max, b.x_max + kSkirt, b.y_min - kSkirt, b.y_max + kSkirt, height(middle, hf.cols - 1));
  const double dx = (b.x_max - b.x_min) / (hf.cols - 1);
  for (const int row : {0, hf.rows - 1}) {
    const double y0 = row == 0 ? b.y_min - kSkirt : b.y_max;
    const double y1 = row == 0 ? b.y_min : b.y_max + kSkirt;
    int first = 0;
    for (int col = 1; col <= hf.cols; ++col) {
      if (col < hf.cols && std::abs(height(row, col) - height(row, first)) < kSkirtStep) continue;
      // samples first .. col - 1, each standing for the ground within dx / 2 of it
      const double x0 = std::max(b.x_min, b.x_min + (first - 0.5) * dx);
      const double x1 = std::min(b.x_max, b.x_min + (col - 0.5) * dx);
      box(x0, x1, y0, y1, height(row, first));
      first = col;
    }
  }
}

void WriteTerrain(std::ostringstream& x, const TerrainMap& terrain, const HfieldLayout& hf,
                  const RobotModel& robot) {
  const auto& b = hf.bounds;
  x << "    <geom name=\"terrain\" type=\"hfield\" hfield=\"terrain\" group=\"2\" pos=\""
    << Vec((b.x_min + b.x_max) / 2, (b.y_min + b.y_max) / 2, hf.z_base)
    << "\" contype=\"1\" conaffinity=\"0\" rgba=\"0.55 0.5 0.42 1\"/>\n";
  WriteSkirts(x, hf);
  x << "    <geom name=\"abyss\" type=\"plane\" size=\"50 50 1\" pos=\"0 0 " << Num(kAbyssFloor)
    << "\" group=\"2\" contype=\"1\" conaffinity=\"0\" rgba=\"0.2 0.2 0.25 1\"/>\n";
  // soft ground: a light platform on a spring; a foot carrying its share of the weight pushes
  // it down to the full `sink`
  const double foot_share = robot.TotalMass() * kGravity / robot.leg_count;
  int k = 0;
  for (const TerrainMap::SoftPatch& patch : terrain.soft_patches()) {
    const double stiffness = foot_share / patch.sink;
    const double mass = 0.05;
    x << "    <body name=\"soft" << k << "\" pos=\""
      << Vec(patch.center.x(), patch.center.y(), patch.surface_height - kSoftPlatformThickness / 2)
      << "\">\n";
    // the spring's rest above the surface by the platform's own weight, so that unloaded it
    // stays level with the ground around it
    x << "      <joint name=\"soft" << k << "_slide\" type=\"slide\" axis=\"0 0 1\" range=\""
      << Num(-patch.sink) << " 0\" stiffness=\"" << Num(stiffness) << "\" springref=\""
      << Num(mass * kGravity / stiffness) << "\" damping=\""
      << Num(2 * std::sqrt(stiffness * (mass + robot.TotalMass() / robot.leg_count))) << "\"/>\n";
    x << "      <geom type=\"box\" size=\""
      << Vec(patch.size.x() / 2, patch.size.y() / 2, kSoftPlatformThickness / 2) << "\" mass=\""
      << Num(mass) << "\" group=\"2\" contype=\"1\" conaffinity=\"0\" rgba=\"0.45 0.6 0.3 1\"/>\n";
    x << "    </body>\n";
    ++k;
  }
}

// The highest the ground can be at (x, y) as MuJoCo sees it. Its height field is a surface of
// triangles between the samples: within the sample cell holding (x, y), the higher of its two
// triangulations (either diagonal). A soft patch's platform counts where it is (the field holds
// the rigid ground under it); beyond the field, the terrain's highest within one cell.
double HighestGroundNear(const HfieldLayout& hf, const TerrainMap& terrain, double x, double y) {
  const auto& b = hf.bounds;
  const double dx = (b.x_max - b.x_min) / (hf.cols - 1), dy = (b.y_max - b.y_min) / (hf.rows - 1);
  const double u = (x - b.x_min) / dx, v = (y - b.y_min) / dy;
  if (u < 0 || v < 0 || u > hf.cols - 1 || v > hf.rows - 1) {
    return terrain.MaxHeight({x - dx, x + dx, y - dy, y + dy});
  }
  const int c = std::min(static_cast<int>(u), hf.cols - 2);
  const int r = std::min(static_cast<int>(v), hf.rows - 2);
  const double fu = u - c, fv = v - r;
  const auto at = [&](int rr, int cc) {
    return static_cast<double>(hf.heights[rr * hf.cols + cc]);
  };
  const double h00 = at(r, c), h10 = at(r, c + 1), h01 = at(r + 1, c), h11 = at(r + 1, c + 1);
  const double along_00_11 = fu >= fv ? h00 + fu * (h10 - h00) + fv * (h11 - h10)
                                      : h00 + fv * (h01 - h00) + fu * (h11 - h01);
  const double along_10_01 = fu + fv <= 1 ? h00 + fu * (h10 - h00) + fv * (h01 - h00)
                                          : h11 + (1 - fu) * (h01 - h11) + (1 - fv) * (h10 - h11);
  return std::max({along_00_11, along_10_01, terrain.Height(x, y)});
}

// How far the points of the leg's links, at most kClearanceSpacing apart, clear the ground
// under them by more than kLinkClearance (m; negative: too close or inside), for the body at
// (x, y, z) turned by yaw (cosine c, sine s). The foot is not among them: it is placed
// kReleaseClearance above the ground under the reference foot, as an unraised leg's is (held
// to the ground's highest near it, a raised foot started up to 2 cm higher on uneven ground,
// and genghis2 settled there later: 20 of 48 runs within 5 s against 24).
double LinkClearance(const LegModel& leg, const JointAngles& q, double x, double y, double z,
                     double c, double s, const HfieldLayout& hf, const TerrainMap& terrain) {
  const auto ends = LinkEnds(leg, q);
  double least = INFINITY;
  for (int j = 0; j < leg.joint_count; ++j) {
    const int points = 1 + static_cast<int>(std::ceil(leg.links[j].length / kClearanceSpacing));
    const int last = j == leg.joint_count - 1 ? points - 1 : points;
    for (int k = 0; k <= last; ++k) {
      const Vec3 p = ends[j] + (ends[j + 1] - ends[j]) * (static_cast<double>(k) / points);
      const double ground =
          HighestGroundNear(hf, terrain, x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
      least = std::min(least, z + p.z() - leg.links[j].radius - kLinkClearance - ground);
    }
  }
  return least;
}

}  // namespace

// Samples of the height field at most: 100 MB of them, and MuJoCo keeps its own copy.
constexpr double kMaxHeightFieldSamples = 2.5e7;

HfieldLayout PlanHfield(const Scenario& scenario, const TerrainMap& terrain) {
  HfieldLayout hf;
  std::optional<double> goal_x, goal_y;
  if (scenario.goal.kind == Goal::Kind::kX) goal_x = scenario.goal.value;
  if (scenario.goal.kind == Goal::Kind::kY) goal_y = scenario.goal.value;
  hf.bounds = terrain.Extent(scenario.start_x, scenario.start_y, goal_x, goal_y, 1.5);
  // a world too large for its height field to be held in memory (a feature, start or goal far
  // away) is the scenario's fault: said so, not left to fail an allocation
  const double resolution = scenario.physics.terrain_resolution;
  const double width = hf.bounds.x_max - hf.bounds.x_min, depth = hf.bounds.y_max - hf.bounds.y_min;
  if (!((std::ceil(width / resolution) + 1) * (std::ceil(depth / resolution) + 1) <=
        kMaxHeightFieldSamples)) {
    throw InputError(scenario.file.empty() ? "scenario" : scenario.file, "terrain",
                     "its features, start and goal within a height field of at most 2.5e7 samples "
                     "at terrain_resolution " +
                         FormatNumber(resolution) + " m (100 m by 100 m at 2 cm)",
                     "a world " + FormatNumber(width) + " m by " + FormatNumber(depth) + " m");
  }
  terrain.Sample(hf.bounds, resolution, hf.heights, hf.rows, hf.cols);
  hf.z_base = std::min(terrain.MinHeight(hf.bounds), -0.05);
  hf.z_range = std::max(terrain.MaxHeight(hf.bounds) - hf.z_base, 0.01);
  return hf;
}

Release PlanRelease(const RobotModel& robot, const Scenario& scenario, const TerrainMap& terrain,
                    const HfieldLayout& hfield) {
  const double c = std::cos(scenario.start_yaw), s = std::sin(scenario.start_yaw);
  std::array<double, kMaxLegs> ground{};  // under each reference foot, plus the foot's radius
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    const Vec3& p = leg.p_BF_reference;
    ground[i] = terrain.Height(scenario.start_x + c * p.x() - s * p.y(),
                               scenario.start_y + s * p.x() + c * p.y()) +
                leg.links[leg.joint_count - 1].radius + kReleaseClearance;
  }
  const int n = robot.leg_count;
  std::vector<double> sorted(ground.begin(), ground.begin() + n);
  std::sort(sorted.begin(), sorted.end());
  const double median = (sorted[(n - 1) / 2] + sorted[n / 2]) / 2;
  double reference_z = 0.0;
  for (int i = 0; i < n; ++i) reference_z += robot.legs[i].p_BF_reference.z() / n;

  Release release;
  release.body_z = median - reference_z;
  // never inside the ground: the underside clears whatever is below the body
  const Vec3 h = robot.body.size / 2;
  for (double u = -h.x(); u <= h.x() + 1e-9; u += h.x() / 8) {
    for (double v = -h.y(); v <= h.y() + 1e-9; v += h.y() / 4) {
      const double under =
          terrain.Height(scenario.start_x + c * u - s * v, scenario.start_y + s * u + c * v);
      release.body_z = std::max(release.body_z, under + h.z() + kReleaseClearance);
    }
  }
  for (int i = 0; i < n; ++i) {
    const LegModel& leg = robot.legs[i];
    release.q[i] = leg.q_reference;
    // (a leg on the median ground is at its reference but for rounding)
    if (ground[i] - release.body_z <= leg.p_BF_reference.z() + 1e-9) continue;
    // over higher ground: raised until every link clears it (not the foot alone: a 2-joint leg
    // raised onto a box by its foot can swing its shin through the box's edge), kRaiseStep at a
    // time; a leg that cannot be raised farther lifts the body instead
    double lift = 0.0;
    for (int attempt = 0; attempt < kMaxRaiseSteps; ++attempt) {
      Vec3 raised = leg.p_BF_reference;
      raised.z() = std::max(ground[i] - release.body_z + lift, leg.p_BF_reference.z());
      const IkResult ik = leg.joint_count == 3 ? InverseKinematics(leg, raised)
                                               : InverseKinematicsXZ(leg, raised, leg.q_reference);
      release.q[i] = ik.q;
      if (ik.status != IkStatus::kOk) {
        // out of the leg's reach: lift the whole body instead
        release.body_z += std::max(raised.z() - ForwardKinematics(leg, ik.q).z(), kRaiseStep);
        lift = 0.0;
        continue;
      }
      if (LinkClearance(leg, ik.q, scenario.start_x, scenario.start_y, release.body_z, c, s, hfield,
                        terrain) >= 0) {
        break;
      }
      lift += kRaiseStep;
    }
  }
  return release;
}

std::string BuildMjcf(const RobotModel& robot, const Scenario& scenario, const TerrainMap& terrain,
                      const HfieldLayout& hf, const Release& release) {
  const PhysicsSettings& ph = scenario.physics;
  std::ostringstream x;
  x << "<mujoco model=\"" << robot.name << "\">\n";
  x << "  <compiler autolimits=\"true\" angle=\"radian\"/>\n";
  x << "  <option timestep=\"" << Num(ph.timestep)
    << "\" integrator=\"Euler\" gravity=\"0 0 -9.81\"/>\n";
  x << "  <visual><global offwidth=\"1920\" offheight=\"1080\"/></visual>\n";
  // the scene's size for the renderer (its near and far planes and its shadows scale with it):
  // the height field's, not that of the skirts 50 m out, which would clip the robot away
  {
    const auto& f = hf.bounds;
    const double extent = std::max(1.0, 0.5 * std::hypot(f.x_max - f.x_min, f.y_max - f.y_min));
    x << "  <statistic center=\"" << Vec((f.x_min + f.x_max) / 2, (f.y_min + f.y_max) / 2, 0)
      << "\" extent=\"" << Num(extent) << "\"/>\n";
  }
  // the joints' default armature is the soft patches' slides'; each leg joint sets its own
  x << "  <default>\n    <geom friction=\"" << Num(ph.friction) << " 0.005 0.0001\" solref=\""
    << Num(ph.contact_timeconst) << " " << Num(ph.contact_dampratio)
    << "\" rgba=\"0.8 0.6 0.2 1\"/>\n    <joint armature=\"" << Num(kTunedArmature) << "\"/>\n"
    << "  </default>\n";
  const auto& b = hf.bounds;
  x << "  <asset>\n    <hfield name=\"terrain\" nrow=\"" << hf.rows << "\" ncol=\"" << hf.cols
    << "\" size=\"" << Num((b.x_max - b.x_min) / 2) << " " << Num((b.y_max - b.y_min) / 2) << " "
    << Num(hf.z_range) << " 0.1\"/>\n  </asset>\n";
  x << "  <worldbody>\n";
  x << "    <light directional=\"true\" pos=\"0 0 3\" dir=\"0.3 0.2 -1\"/>\n";
  WriteTerrain(x, terrain, hf, robot);

  const Vec3 h = robot.body.size / 2;
  x << "    <body name=\"torso\" pos=\"" << Vec(scenario.start_x, scenario.start_y, release.body_z)
    << "\" quat=\"" << YawQuat(scenario.start_yaw) << "\">\n";
  x << "      <freejoint name=\"root\"/>\n";
  x << "      <inertial pos=\"0 0 0\" mass=\"" << Num(robot.body.inertial.mass)
    << "\" diaginertia=\"" << Vec(robot.body.inertial.inertia_diag) << "\"/>\n";
  x << "      <geom name=\"torso_geom\" type=\"box\" size=\"" << Vec(h)
    << "\" contype=\"2\" conaffinity=\"9\" rgba=\"0.25 0.3 0.35 1\"/>\n";  // 8: skirts
  WriteBodySensorsSites(x, robot);
  for (int i = 0; i < robot.leg_count; ++i) WriteLeg(x, robot, i);
  x << "    </body>\n  </worldbody>\n";

  x << "  <actuator>\n";
  for (int i = 0; i < robot.leg_count; ++i) {
    const LegModel& leg = robot.legs[i];
    for (int j = 0; j < leg.joint_count; ++j) {
      const JointModel& joint = leg.joints[j];
      x << "    <position name=\"leg" << i << "_servo" << j << "\" joint=\"leg" << i << "_joint"
        << j << "\" kp=\"" << Num(ServoStiffness(joint)) << "\" ctrlrange=\""
        << Num(joint.min_angle) << " " << Num(joint.max_angle) << "\" forcerange=\""
        << Num(-joint.max_torque) << " " << Num(joint.max_torque) << "\"/>\n";
    }
  }
  x << "  </actuator>\n  <sensor>\n";
  for (int i = 0; i < robot.leg_count; ++i) {
    x << "    <touch name=\"leg" << i << "_touch\" site=\"leg" << i << "_foot\"/>\n";
  }
  if (robot.sensors.body_contacts) {
    for (int k = 0; k < 3; ++k)
      x << "    <touch name=\"belly" << k << "_touch\" site=\"belly" << k << "\"/>\n";
    x << "    <touch name=\"bumper_touch\" site=\"bumper\"/>\n";
  }
  x << "  </sensor>\n</mujoco>\n";
  return x.str();
}

}  // namespace terrapod::sim
