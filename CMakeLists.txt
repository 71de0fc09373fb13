cmake_minimum_required(VERSION 3.25)
project(terrapod VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Werror=return-type)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(glfw3 3.3 REQUIRED)

# One library per folder; the links below are the architecture's dependency graph.
add_library(terrapod_model
  src/model/leg_kinematics.cc
  src/model/range_sensors.cc
  src/model/reach.cc
  src/model/robot_model.cc)
target_include_directories(terrapod_model PUBLIC include)
target_link_libraries(terrapod_model PUBLIC Eigen3::Eigen)

add_library(terrapod_posture
  src/posture/rigid_transform.cc
  src/posture/posture_distance.cc
  src/posture/optimal_posture.cc
  src/posture/step_groups.cc
  src/posture/balances.cc)
target_link_libraries(terrapod_posture PUBLIC terrapod_model)

add_library(terrapod_terrain
  src/terrain/foot_support.cc
  src/terrain/leg_motion.cc
  src/terrain/ground_accommodation.cc
  src/terrain/foothold_search.cc
  src/terrain/foothold_trial.cc
  src/terrain/leg_collision_avoidance.cc
  src/terrain/slope_adaptation.cc
  src/terrain/obstacle_avoidance.cc
  src/terrain/extreme_situations.cc
  src/terrain/terrain_level.cc)
target_link_libraries(terrapod_terrain PUBLIC terrapod_posture terrapod_model)

add_library(terrapod_movement src/movement/token_ring.cc src/movement/movement_level.cc)
target_link_libraries(terrapod_movement PUBLIC terrapod_terrain terrapod_model)

add_library(terrapod_drive src/drive/drive_level.cc)
target_link_libraries(terrapod_drive PUBLIC terrapod_terrain terrapod_model)

add_library(terrapod_controller src/controller.cc src/size_scaling.cc)
target_link_libraries(terrapod_controller PUBLIC terrapod_drive terrapod_movement terrapod_terrain
  terrapod_posture terrapod_model)

# The baseline the course measures terrapod against: a fixed periodic tripod gait.
add_library(terrapod_baseline src/baseline/tripod_trajectory.cc src/baseline/fixed_tripod.cc)
target_link_libraries(terrapod_baseline PUBLIC terrapod_model)

add_library(terrapod_io src/io/input_error.cc src/io/input_file.cc src/io/yaml_reader.cc
  src/io/robot_file.cc
  src/io/scenario.cc src/io/scenario_file.cc src/io/csv_table.cc src/io/gait_diagram.cc
  src/io/sensing_report.cc src/io/leg_events.cc src/io/scenario_sweep.cc
  src/io/expectation_reader.cc)
target_link_libraries(terrapod_io PUBLIC terrapod_controller terrapod_model PRIVATE yaml-cpp)
target_compile_definitions(terrapod_io PUBLIC TERRAPOD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The simulator: the only code that includes MuJoCo.
add_library(terrapod_sim
  sim/terrain_map.cc
  sim/mjcf_builder.cc
  sim/world.cc
  sim/servo_model.cc
  sim/sensor_model.cc
  sim/run_metrics.cc
  sim/expectations.cc
  sim/scenario_controller.cc
  sim/scenario_runner.cc
  sim/bench_runner.cc
  sim/bench_report.cc
  sim/result_json.cc
  sim/tick_log.cc
  sim/viewer_controls.cc
  sim/overlay_text.cc)
target_include_directories(terrapod_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(terrapod_sim PUBLIC terrapod_controller terrapod_baseline terrapod_io
  mujoco::mujoco
  nlohmann_json::nlohmann_json Threads::Threads)

# Pictures of the simulation: MuJoCo's renderer in a GLFW window or off screen, and ffmpeg.
add_library(terrapod_render
  sim/gl_window.cc
  sim/scene_renderer.cc
  sim/video_encoder.cc
  sim/scenario_recorder.cc
  sim/viewer.cc)
target_link_libraries(terrapod_render PUBLIC terrapod_sim PRIVATE glfw)

add_subdirectory(apps/terrapod)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
