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
fb_test(test_clutter fb_world)
fb_test(test_formation fb_world)
# The suites that use LibTorch run under its own main (torch_test_main.cpp: one intra-op thread).
function(fb_torch_test name)
  add_executable(${name} ${name}.cpp torch_test_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest fb_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
foreach(suite test_replay test_agent test_model_file test_trainer test_native_update)
  fb_torch_test(${suite} fb_learning)
endforeach()
fb_torch_test(test_dqn_controller fb_learning fb_shield)
fb_test(test_controllers fb_baselines fb_planners fb_shield fb_ompl)
fb_test(test_shield fb_shield)
fb_test(test_conditions fb_shield)
fb_torch_test(test_eval fb_eval)

# Command-line behaviour: bad input, outputs, determinism, map generation.
foreach(case compare_unknown_controller compare_followers compare_conditions compare_presets readme_blocks compare_controller_text atomic_writes_sync train_leader_damaged_checkpoint compare_unknown_parameter compare_bad_numbers compare_missing_map
        compare_malformed_map compare_bad_model compare_unwritable_out compare_writes_outputs
        compare_delay_sweep compare_ompl_log compare_unknown_maps compare_suite compare_models_side_by_side make_maps_deterministic make_maps_suite make_maps_clutter make_maps_scale train_leader_bad_input train_leader_kill_resume train_leader_average train_leader_throughput train_leader_preset train_leader_nstep_resume train_leader_learner train_leader_gemm train_leader_followers train_leader_resume_path study_merge paired_script plot_runs plot_training stability_script selection_script docs_links tree_size help)
  add_test(NAME cli.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case}
           $<TARGET_FILE_DIR:compare> ${PROJECT_SOURCE_DIR})
endforeach()
set_tests_properties(cli.tree_size PROPERTIES SKIP_RETURN_CODE 77)

if(FB_BUILD_BENCH)  # the benchmark programs are built: the machine probes run and report
  add_test(NAME cli.bench_machine_probes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh bench_machine_probes
           $<TARGET_FILE_DIR:compare> ${PROJECT_SOURCE_DIR})
endif()

# The study on a real single-node Slurm cluster (munged, slurmctld, slurmd started by the test).
add_test(NAME slurm.tiny_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh
         $<TARGET_FILE_DIR:compare> ${PROJECT_SOURCE_DIR})
# Skipped (exit 77) where Slurm cannot run (not root, or no Slurm); under CI=true it must run.
set_tests_properties(slurm.tiny_study PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)

# The Python module through pytest (Debian's python3-pytest), one test per file of python/tests.
if(TARGET fb_python_core)
  foreach(file test_env test_vector_env test_maps_models_bench test_example)
    add_test(NAME python.${file} COMMAND ${FB_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${PROJECT_SOURCE_DIR}/python/tests/${file}.py WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${file} PROPERTIES ENVIRONMENT "PYTHONPATH=${FB_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  if(FB_BUILD_BENCH)  # the benchmark of Env and VectorEnv runs and prints its three figures
    add_test(NAME python.bench_env COMMAND ${FB_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python_env.py
             --seconds 0.2 --bench $<TARGET_FILE:bench_world> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.bench_env PROPERTIES ENVIRONMENT "PYTHONPATH=${FB_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1"
                         PASS_REGULAR_EXPRESSION "VectorEnv\\(16\\).*steps/s")
  endif()
endif()
