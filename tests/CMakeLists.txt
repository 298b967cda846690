include(GoogleTest)
function(fb_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main fb_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "FB_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()

fb_test(test_collision fb_collision)
fb_test(test_map fb_world)
fb_test(test_robots fb_world)
fb_test(test_env fb_world)
fb_test(test_fair_starts fb_world)
fb_test(test_descriptors fb_world)
add_executable(test_learning test_learning.cpp torch_test_main.cpp)
target_link_libraries(test_learning PRIVATE fb_learning GTest::gtest fb_warnings)
gtest_discover_tests(test_learning DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_executable(test_native_update test_native_update.cpp torch_test_main.cpp)
target_link_libraries(test_native_update PRIVATE fb_learning GTest::gtest fb_warnings)
gtest_discover_tests(test_native_update DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
fb_test(test_controllers fb_baselines fb_planners fb_ompl)
add_executable(test_eval test_eval.cpp torch_test_main.cpp)
target_link_libraries(test_eval PRIVATE fb_eval GTest::gtest fb_warnings)
gtest_discover_tests(test_eval DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Command-line behaviour: bad input, outputs, determinism, map generation.
foreach(case compare_unknown_controller compare_unknown_parameter compare_bad_numbers compare_missing_map
        compare_malformed_map compare_bad_model compare_unwritable_out compare_writes_outputs
        compare_delay_sweep compare_ompl_log compare_unknown_maps compare_suite compare_models_side_by_side make_maps_deterministic make_maps_suite train_leader_bad_input train_leader_kill_resume train_leader_average train_leader_preset train_leader_nstep_resume train_leader_learner train_leader_resume_path study_merge paired_script plot_runs plot_training stability_script selection_script help)
  add_test(NAME cli.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case}
           $<TARGET_FILE_DIR:compare> ${PROJECT_SOURCE_DIR})
endforeach()

# The study on a real single-node Slurm cluster (munged, slurmctld, slurmd started by the test).
add_test(NAME slurm.tiny_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh
         $<TARGET_FILE_DIR:compare> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.tiny_study PROPERTIES TIMEOUT 900)
