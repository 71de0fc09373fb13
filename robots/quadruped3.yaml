# A four-legged crawler with 3-joint legs: the hexapod3 leg design on a body of similar size,
# legs at the body's corners (1 front left, 2 front right, 3 rear left, 4 rear right).
# Format: docs/robot-format.md. Lengths in m, masses in kg, inertias in kg m^2.
#
# Inertias are computed from the shapes, about each part's centre of mass:
#   body box (length l along x, width w along y, height h along z, mass m):
#     ixx = m (w^2 + h^2) / 12, iyy = m (l^2 + h^2) / 12, izz = m (l^2 + w^2) / 12
#   link, a solid cylinder along its x axis (length L, radius r, mass m):
#     ixx = m r^2 / 2, iyy = izz = m (3 r^2 + L^2) / 12
# Each link's mass includes its servo. Total mass: 0.7 + 4 (0.07 + 0.08 + 0.05) = 1.5 kg.
name: quadruped3
description: "Four-legged crawler with PhantomX-size 3-joint legs"

body:
  size: [0.24, 0.12, 0.05]
  mass: 0.7
  # 0.7 (0.12^2 + 0.05^2) / 12, 0.7 (0.24^2 + 0.05^2) / 12, 0.7 (0.24^2 + 0.12^2) / 12
  inertia: [0.000985833, 0.00350583, 0.0042]

# Sensors: a 3-joint crawler: servo loads read continuously, an IMU gives pitch and roll.
sensors:
  load_valid_only_when_still: false
  foot_contacts: false
  inclinometer: pitch_roll
  body_contacts: true
  whiskers: true
  # long enough to reach past the front feet at the front of their stroke, so a wall touches
  # the whiskers before the feet (as on hexapod3 and octopod3)
  whisker_length: 0.16
  range_sensors: 4
  range_max: 0.8

leg_types:
  crawler_leg:
    # Angle 0 continues the previous segment straight; with axis [0, -1, 0] a positive angle
    # raises the segment.
    joints:
      - {name: coxa, axis: [0, 0, 1], range_deg: [-75, 75], max_speed: 11.9, max_torque: 1.5}
      - {name: femur, axis: [0, -1, 0], range_deg: [-100, 100], max_speed: 11.9, max_torque: 1.5}
      - {name: tibia, axis: [0, -1, 0], range_deg: [-150, 150], max_speed: 11.9, max_torque: 1.5}
    links:
      # coxa: 0.07 (0.015^2) / 2, 0.07 (3 0.015^2 + 0.052^2) / 12 (twice)
      - {length: 0.052, radius: 0.015, mass: 0.07, inertia: [7.875e-6, 1.97108e-5, 1.97108e-5]}
      # femur: 0.08 (0.015^2) / 2, 0.08 (3 0.015^2 + 0.066^2) / 12 (twice)
      - {length: 0.066, radius: 0.015, mass: 0.08, inertia: [9.0e-6, 3.354e-5, 3.354e-5]}
      # tibia: 0.05 (0.010^2) / 2, 0.05 (3 0.010^2 + 0.133^2) / 12 (twice)
      - {length: 0.133, radius: 0.010, mass: 0.05, inertia: [2.5e-6, 7.49542e-5, 7.49542e-5]}

# Reference feet along each mount's yaw (diagonally out from the corners), 0.15 m out from the
# mount (0.15 cos 45 = 0.106066) and 0.10 m below it, knee up.
legs:
  - {name: front_left, type: crawler_leg, mount: {xyz: [0.12, 0.06, 0.0], yaw_deg: 45}, reference_foot: [0.226066, 0.166066, -0.10]}
  - {name: front_right, type: crawler_leg, mount: {xyz: [0.12, -0.06, 0.0], yaw_deg: -45}, reference_foot: [0.226066, -0.166066, -0.10]}
  - {name: rear_left, type: crawler_leg, mount: {xyz: [-0.12, 0.06, 0.0], yaw_deg: 135}, reference_foot: [-0.226066, 0.166066, -0.10]}
  - {name: rear_right, type: crawler_leg, mount: {xyz: [-0.12, -0.06, 0.0], yaw_deg: -135}, reference_foot: [-0.226066, -0.166066, -0.10]}

# neighbour_ring is left out: derived from the geometry, 1-3-4-2.
