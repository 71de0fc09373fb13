add_executable(posture_bench posture_bench.cc)
target_link_libraries(posture_bench PRIVATE terrapod_io terrapod_controller benchmark::benchmark)
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE terrapod_sim benchmark::benchmark)
add_custom_target(benchmarks DEPENDS posture_bench sim_bench)
# The baseline's tuning sweep (docs/baseline.md), run by `make tune-baseline`, not by `make bench`.
add_executable(tune_fixed_tripod tune_fixed_tripod.cc)
target_link_libraries(tune_fixed_tripod PRIVATE terrapod_sim)
