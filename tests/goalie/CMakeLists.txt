# Goalie tests: the shooting drill on the in-process fuzzball-server simulation.
if(TARGET fuzzball_server)
  fuzzball_add_gtest(goalie_drill_test SOURCES shooting_drill_test.cpp
    LIBS fuzzball_goalie fuzzball_server)
endif()
