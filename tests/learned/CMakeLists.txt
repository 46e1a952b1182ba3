# Tests of the learned decision (agent/learned). `ctest -L learned` selects them.
set_property(DIRECTORY PROPERTY LABELS learned)
fuzzball_add_gtest(learned_features_test SOURCES features_test.cpp LIBS fuzzball_agent)
fuzzball_add_gtest(learned_decision_test SOURCES decision_test.cpp heuristic_test.cpp activity_choice_test.cpp
  LIBS fuzzball_agent)
fuzzball_add_gtest(learned_lifecycle_test SOURCES lifecycle_test.cpp LIBS fuzzball_agent)
# 1 run x 2 short games through scripts/train.sh.
add_test(NAME learned_train_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_e2e_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(learned_train_e2e PROPERTIES TIMEOUT 1500 LABELS learned)
add_test(NAME learned_bad_vectors
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_vectors_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(learned_bad_vectors PROPERTIES TIMEOUT 120 LABELS learned)
