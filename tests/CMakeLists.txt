include(GoogleTest)

# One test binary per library folder, mirroring the source tree.
function(terrapod_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE terrapod_io terrapod_controller GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

terrapod_test(model_tests model/leg_kinematics_test.cc model/robot_model_test.cc)
terrapod_test(posture_tests posture/rigid_transform_test.cc posture/posture_distance_test.cc
  posture/optimal_posture_test.cc posture/balances_test.cc posture/two_joint_balances_test.cc)
terrapod_test(io_tests io/robot_file_test.cc)
terrapod_test(controller_tests controller/controller_test.cc controller/allocation_test.cc)
