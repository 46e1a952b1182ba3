# Coach tests: the type assignment on hand-made types, the coach section of team.yaml, and
# a short game on fuzzball-server with the coach (types checked in the rcg).
fuzzball_add_gtest(coach_assignment_test SOURCES assignment_test.cpp LIBS fuzzball_coach)
fuzzball_add_gtest(coach_config_test SOURCES config_test.cpp LIBS fuzzball_coach)
add_test(NAME coach_game
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coach_game_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(coach_game PROPERTIES TIMEOUT 180)
