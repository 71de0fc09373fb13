include(GoogleTest)

# One test binary per library folder, mirroring the source tree. Label "unit" for the fast
# tests, "scenario" for the real MuJoCo runs.
function(terrapod_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE terrapod_sim terrapod_io terrapod_controller
    GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()

terrapod_test(model_tests unit model/leg_kinematics_test.cc model/robot_model_test.cc
  model/reach_test.cc)
terrapod_test(posture_tests unit posture/rigid_transform_test.cc posture/posture_distance_test.cc
  posture/optimal_posture_test.cc posture/balances_test.cc posture/two_joint_balances_test.cc
  posture/step_groups_test.cc)
terrapod_test(io_tests unit io/robot_file_test.cc io/scenario_file_test.cc
  io/gait_diagram_test.cc io/sensing_report_test.cc io/leg_events_test.cc io/scenario_sweep_test.cc
  io/expectation_reader_test.cc)
terrapod_test(terrain_tests unit terrain/foothold_search_test.cc terrain/foothold_trial_test.cc
              terrain/deep_foothold_test.cc terrain/shift_landing_test.cc
              terrain/switch_debounce_test.cc terrain/step_descent_test.cc
              terrain/awaiting_step_test.cc terrain/extreme_situations_test.cc
              terrain/leg_collision_avoidance_test.cc terrain/sinking_foothold_test.cc)
terrapod_test(movement_tests unit movement/token_ring_test.cc movement/movement_level_test.cc)
terrapod_test(drive_tests unit drive/drive_level_test.cc)
terrapod_test(controller_tests unit controller/controller_test.cc controller/allocation_test.cc
  controller/size_scaling_test.cc)
terrapod_test(baseline_tests unit baseline/fixed_tripod_test.cc)
terrapod_test(sim_tests unit sim/terrain_map_test.cc sim/sim_unit_test.cc
  sim/viewer_controls_test.cc sim/bench_report_test.cc sim/bench_runner_test.cc
  sim/expectations_test.cc)
terrapod_test(scenario_tests scenario sim/scenario_run_test.cc sim/terrain_adaptation_test.cc
  sim/walking_test.cc sim/movement_experiments_test.cc sim/paper_experiments_test.cc
  sim/input_hook_test.cc sim/fixed_tripod_walking_test.cc sim/token_start_test.cc
  sim/step_order_test.cc sim/turning_radius_test.cc sim/tick_log_test.cc sim/robot_sizes_test.cc)

# The command line: bad input is one line on stderr and exit status 2.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_bad_input.sh)
foreach(case unknown-key wrong-type unknown-terrain out-of-range missing-robot syntax
    level-not-built nan neighbours-both-tokens unknown-measure not-a-bool)
  add_test(NAME cli.run_rejects.${case}
    COMMAND ${expect} "${case}.yaml" $<TARGET_FILE:terrapod> run ${bad}/${case}.yaml)
  set_tests_properties(cli.run_rejects.${case} PROPERTIES LABELS scenario)
endforeach()
add_test(NAME cli.run_rejects.robot-walking
  COMMAND ${expect} "bad-walking.yaml:51: walking.stroke" $<TARGET_FILE:terrapod> run ${bad}/robot-walking.yaml)
add_test(NAME cli.run_rejects.missing-file
  COMMAND ${expect} "no-such-file.yaml" $<TARGET_FILE:terrapod> run no-such-file.yaml)
add_test(NAME cli.run_rejects.unwritable-json
  COMMAND ${expect} "/no/such/dir/r.json" $<TARGET_FILE:terrapod> run stand-flat --json
  /no/such/dir/r.json --quiet)
add_test(NAME cli.gait_rejects.missing-log
  COMMAND ${expect} "no-such-log.csv" $<TARGET_FILE:terrapod> gait no-such-log.csv --svg out.svg)
set_tests_properties(cli.gait_rejects.missing-log PROPERTIES LABELS scenario)
add_test(NAME cli.sensing_rejects.missing-log
  COMMAND ${expect} "no-such-log.csv" $<TARGET_FILE:terrapod> sensing no-such-log.csv)
set_tests_properties(cli.sensing_rejects.missing-log PROPERTIES LABELS scenario)
add_test(NAME cli.events_rejects.missing-log
  COMMAND ${expect} "no-such-log.csv" $<TARGET_FILE:terrapod> events no-such-log.csv)
set_tests_properties(cli.events_rejects.missing-log PROPERTIES LABELS scenario)
# a robot outside the sizes the defaults were tuned on is told how they are scaled for it (its
# stroke, 0.625 x 6 cm, then kept within 0.8 of its feet's reach)
add_test(NAME cli.robot.prints_size_scale COMMAND $<TARGET_FILE:terrapod> robot hexapod3-small)
set_tests_properties(cli.robot.prints_size_scale PROPERTIES LABELS scenario
  PASS_REGULAR_EXPRESSION "every foot reaches 4.4 cm ahead of and behind its reference foot\nsize: stands 5.0 cm high, outside the 8 to 10 cm [^\n]* scaled by 0.625\nwalking: stroke 3.52 cm, turning by 3.52 cm, balances' foot speed up to 0.0312 m/s, steps lifted 1.6 cm at 0.156 m/s")
add_test(NAME cli.sweep_rejects.bad-set
  COMMAND ${expect} "--set: expected KEY=VALUE" $<TARGET_FILE:terrapod> sweep stand-flat --set seed
  --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-bad)
add_test(NAME cli.sweep_rejects.out-of-range
  COMMAND ${expect} "terrain[0].depth" $<TARGET_FILE:terrapod> sweep
  terrain-adaptation/hole-8cm-under-leg-genghis2 --set terrain.0.depth=-1
  --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-bad)
add_test(NAME cli.posture_rejects.bad-robot
  COMMAND ${expect} "nosuch" $<TARGET_FILE:terrapod> posture nosuch)
set_tests_properties(cli.run_rejects.robot-walking cli.run_rejects.missing-file
  cli.run_rejects.unwritable-json cli.sweep_rejects.bad-set cli.sweep_rejects.out-of-range
  cli.posture_rejects.bad-robot PROPERTIES LABELS scenario)

# terrapod bench on a three-scenario course: the outputs exist and agree, whatever the job count.
add_test(NAME cli.run.check_exit_status
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_check.sh $<TARGET_FILE:terrapod>
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect)
set_tests_properties(cli.run.check_exit_status PROPERTIES LABELS scenario)
# terrapod run --start K reruns bench's start K (the same result), and a start out of range is
# bad input
add_test(NAME cli.run.start_as_bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_start.sh $<TARGET_FILE:terrapod>
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/mini-course/flat/flat-genghis2.yaml)
set_tests_properties(cli.run.start_as_bench PROPERTIES LABELS scenario)
add_test(NAME cli.run_rejects.start-out-of-range
  COMMAND ${expect} "--start" $<TARGET_FILE:terrapod> run stand-flat --start 101 --quiet)
set_tests_properties(cli.run_rejects.start-out-of-range PROPERTIES LABELS scenario)
add_test(NAME cli.bench.mini_course
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_check.sh $<TARGET_FILE:terrapod>
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/mini-course ${CMAKE_CURRENT_BINARY_DIR}/bench-check)
add_test(NAME cli.bench_rejects.unknown-controller
  COMMAND ${expect} "fixed-tripod" $<TARGET_FILE:terrapod> bench ${CMAKE_CURRENT_SOURCE_DIR}/cli/mini-course
  --controller wave --out ${CMAKE_CURRENT_BINARY_DIR}/bench-bad)
add_test(NAME cli.bench_rejects.zero-starts
  COMMAND ${expect} "--starts" $<TARGET_FILE:terrapod> bench ${CMAKE_CURRENT_SOURCE_DIR}/cli/mini-course
  --starts 0 --out ${CMAKE_CURRENT_BINARY_DIR}/bench-bad)
add_test(NAME cli.bench_rejects.missing-dir
  COMMAND ${expect} "no-such-course" $<TARGET_FILE:terrapod> bench no-such-course)
add_test(NAME cli.bench_rejects.bad-scenario
  COMMAND ${expect} "level-not-built.yaml: levels" $<TARGET_FILE:terrapod> bench ${bad} --quiet
  --out ${CMAKE_CURRENT_BINARY_DIR}/bench-bad)
add_test(NAME cli.bench_rejects.unloadable
  COMMAND ${expect} "unknown-key.yaml:4: gravity" $<TARGET_FILE:terrapod> bench
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench-bad --out ${CMAKE_CURRENT_BINARY_DIR}/bench-bad)
set_tests_properties(cli.bench.mini_course cli.bench_rejects.unknown-controller
  cli.bench_rejects.zero-starts
  cli.bench_rejects.unloadable
  cli.bench_rejects.missing-dir cli.bench_rejects.bad-scenario PROPERTIES LABELS scenario)

# Pictures: a headless recording and the viewer in a virtual display, checked frame by frame;
# the viewer without a display says so in one line. RESOURCE_LOCK: one virtual display at a time.
set(check_video ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_video.sh)
add_test(NAME cli.record.two_seconds_headless
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/record_headless.sh $<TARGET_FILE:terrapod> ${check_video})
add_test(NAME cli.view.in_virtual_display
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/view_xvfb.sh $<TARGET_FILE:terrapod> ${check_video})
set_tests_properties(cli.record.two_seconds_headless cli.view.in_virtual_display PROPERTIES
  LABELS scenario RESOURCE_LOCK xvfb TIMEOUT 120)
add_test(NAME cli.view_rejects.no-display
  COMMAND env -u DISPLAY -u WAYLAND_DISPLAY ${expect} "no display" $<TARGET_FILE:terrapod> view)
add_test(NAME cli.record_rejects.odd-size
  COMMAND ${expect} "--size" $<TARGET_FILE:terrapod> record stand-flat --out x.mp4 --size 321x240)
add_test(NAME cli.record_rejects.bad-size
  COMMAND ${expect} "--size" $<TARGET_FILE:terrapod> record stand-flat --out x.mp4 --size big)
add_test(NAME cli.record_rejects.fps
  COMMAND ${expect} "--fps" $<TARGET_FILE:terrapod> record stand-flat --out x.mp4 --fps 0)
add_test(NAME cli.record_rejects.unwritable
  COMMAND ${expect} "/no/such/dir/x.mp4" $<TARGET_FILE:terrapod> record stand-flat
  --out /no/such/dir/x.mp4 --duration 1)
add_test(NAME cli.record_rejects.missing-scenario
  COMMAND ${expect} "nosuch" $<TARGET_FILE:terrapod> record nosuch --out x.mp4)
set_tests_properties(cli.view_rejects.no-display cli.record_rejects.odd-size
  cli.record_rejects.bad-size cli.record_rejects.fps cli.record_rejects.unwritable
  cli.record_rejects.missing-scenario PROPERTIES LABELS scenario)
