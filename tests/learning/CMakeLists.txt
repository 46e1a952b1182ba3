# Tests of the learning layer (fuzzball_learning and its two tools).
# `ctest -L learning` selects these tests (gtest_discover_tests names tests by suite only).
set_property(DIRECTORY PROPERTY LABELS learning)
fuzzball_add_gtest(learning_fsa_test SOURCES fuzzy_test.cpp LIBS fuzzball_learning)
fuzzball_add_gtest(learning_update_test SOURCES update_test.cpp LIBS fuzzball_learning yaml-cpp)
fuzzball_add_gtest(learning_vector_file_test SOURCES vector_file_test.cpp LIBS fuzzball_learning)
fuzzball_add_gtest(learning_wss_test SOURCES wss_test.cpp LIBS fuzzball_learning)
fuzzball_add_gtest(learning_tileworld_test SOURCES tileworld_test.cpp LIBS fuzzball_learning)
# The end-to-end tests run the built tools.
add_dependencies(learning_wss_test fuzzball_wss)
add_dependencies(learning_tileworld_test fuzzball_tileworld)
