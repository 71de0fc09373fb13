add_executable(terrapod main.cc scenario_path.cc posture_command.cc robot_command.cc
  run_command.cc gait_command.cc view_command.cc record_command.cc bench_command.cc)
target_link_libraries(terrapod PRIVATE terrapod_render terrapod_sim terrapod_io terrapod_controller
  CLI11::CLI11)
