# octopod3 with a walking stroke out of range: loading a scenario for it must stop with the
# robot file's name and the field.
name: octopod3
description: "Eight-legged walker with PhantomX-size 3-joint legs"

body:
  size: [0.36, 0.12, 0.05]
  mass: 1.0
  # 1.0 (0.12^2 + 0.05^2) / 12, 1.0 (0.36^2 + 0.05^2) / 12, 1.0 (0.36^2 + 0.12^2) / 12
  inertia: [0.00140833, 0.0110083, 0.012]

sensors:
  load_valid_only_when_still: false
  foot_contacts: false
  inclinometer: pitch_roll
  body_contacts: true
  whiskers: true
  # long enough to reach past the front feet at the front of their stroke, so a wall touches
  # the whiskers before the feet (at 0.08 m the feet met it first and skipped up its face)
  whisker_length: 0.16
  range_sensors: 4
  range_max: 0.8

leg_types:
  phantom_leg:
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

legs:
  - {name: front_left, type: phantom_leg, mount: {xyz: [0.16, 0.06, 0.0], yaw_deg: 45}, reference_foot: [0.266066, 0.166066, -0.10]}
  - {name: front_right, type: phantom_leg, mount: {xyz: [0.16, -0.06, 0.0], yaw_deg: -45}, reference_foot: [0.266066, -0.166066, -0.10]}
  - {name: second_left, type: phantom_leg, mount: {xyz: [0.055, 0.06, 0.0], yaw_deg: 75}, reference_foot: [0.093823, 0.204889, -0.10]}
  - {name: second_right, type: phantom_leg, mount: {xyz: [0.055, -0.06, 0.0], yaw_deg: -75}, reference_foot: [0.093823, -0.204889, -0.10]}
  - {name: third_left, type: phantom_leg, mount: {xyz: [-0.055, 0.06, 0.0], yaw_deg: 105}, reference_foot: [-0.093823, 0.204889, -0.10]}
  - {name: third_right, type: phantom_leg, mount: {xyz: [-0.055, -0.06, 0.0], yaw_deg: -105}, reference_foot: [-0.093823, -0.204889, -0.10]}
  - {name: rear_left, type: phantom_leg, mount: {xyz: [-0.16, 0.06, 0.0], yaw_deg: 135}, reference_foot: [-0.266066, 0.166066, -0.10]}
  - {name: rear_right, type: phantom_leg, mount: {xyz: [-0.16, -0.06, 0.0], yaw_deg: -135}, reference_foot: [-0.266066, -0.166066, -0.10]}


walking: {stroke: 0.9}
