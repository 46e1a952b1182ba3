# Tests of the training scripts (scripts/train.sh, experiment.sh, slurm_local.sh);
# `ctest -L scripts` selects them. They play short games on fuzzball-server.
set_property(DIRECTORY PROPERTY LABELS scripts)
add_test(NAME scripts_campaign_spec
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_spec_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
add_test(NAME scripts_train_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_resume_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
add_test(NAME scripts_train_retry
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_retry_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
add_test(NAME scripts_slurm_campaign
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
add_test(NAME scripts_learning_samples
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/learning_samples_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME scripts_reward_over_time
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reward_over_time_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME scripts_compare_strength
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_strength_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME scripts_trace_passes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/trace_passes_test.sh ${PROJECT_SOURCE_DIR})
# The campaign check validates every shipped campaign file: 53 s on a loaded machine.
set_tests_properties(scripts_campaign_spec PROPERTIES TIMEOUT 180)
set_tests_properties(scripts_learning_samples scripts_reward_over_time scripts_compare_strength scripts_trace_passes PROPERTIES TIMEOUT 60)
set_tests_properties(scripts_train_resume scripts_train_retry scripts_slurm_campaign PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# Determinism (docs/training.md): a seeded game over UDP twice, against the scripted baseline
# and against ourselves; a seeded campaign with --jobs 1 and --jobs 2.
foreach(opp baseline self)
  add_test(NAME scripts_determinism_${opp}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin ${opp})
endforeach()
add_test(NAME scripts_train_determinism
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_determinism_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(scripts_determinism_baseline scripts_determinism_self scripts_train_determinism
  PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# scripts/match.sh from the checkout: a short game against the baseline (the build's binaries).
add_test(NAME scripts_match_short_game
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/match_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(scripts_match_short_game PROPERTIES TIMEOUT 300)
# setup.sh / ensure_packages.sh / experiment.sh say nothing when nothing is missing.
add_test(NAME scripts_quiet_setup
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quiet_setup_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(scripts_quiet_setup PROPERTIES TIMEOUT 60)
