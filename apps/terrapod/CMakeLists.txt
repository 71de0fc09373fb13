add_executable(terrapod main.cc scenario_path.cc posture_command.cc robot_command.cc
  run_command.cc gait_command.cc sensing_command.cc events_command.cc view_command.cc record_command.cc bench_command.cc
  sweep_command.cc)
target_link_libraries(terrapod PRIVATE terrapod_render terrapod_sim terrapod_io terrapod_controller
  CLI11::CLI11)
# Every subcommand includes CLI11 2.1, a header-only library that costs about 10 s of CPU per
# translation unit (Release). Two unity batches compile it twice instead of eight times, one
# batch per core: the command builds in a third of the CPU time (make demo builds just this).
set_target_properties(terrapod PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
