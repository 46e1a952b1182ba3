# Tests of the training scripts (scripts/train.sh, experiment.sh, slurm_local.sh);
# `ctest -L scripts` selects them. They play short games on fuzzball-server.
set_property(DIRECTORY PROPERTY LABELS scripts)
add_test(NAME scripts_campaign_spec
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_spec_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
add_test(NAME scripts_train_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_resume_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
add_test(NAME scripts_slurm_campaign
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(scripts_campaign_spec PROPERTIES TIMEOUT 60)
set_tests_properties(scripts_train_resume scripts_slurm_campaign PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
