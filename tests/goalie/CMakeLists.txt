# Goalie tests on the in-process fuzzball-server simulation: the shooting drill, and the play
# around a catch (back passes, the kick out).
if(TARGET fuzzball_server)
  fuzzball_add_gtest(goalie_drill_test SOURCES shooting_drill_test.cpp
    LIBS fuzzball_goalie fuzzball_server)
  fuzzball_add_gtest(goalie_catch_play_test SOURCES catch_play_test.cpp
    LIBS fuzzball_goalie fuzzball_server)
endif()
