# Physics tests: the recordings of the real rcssserver (../shared/rcss-traces) replayed step
# by step through the server's own step, heterogeneous types byte for byte, and the formulas the recordings cannot show.
set(PHYSICS_TRACE_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/trace_data.cpp)

fuzzball_add_gtest(server_physics_player_types_test
  SOURCES player_types_test.cpp ${PHYSICS_TRACE_SUPPORT}
  LIBS fuzzball_physics nlohmann_json::nlohmann_json)

fuzzball_add_gtest(server_physics_replay_test
  SOURCES replay_test.cpp replay.cpp replay_server.cpp ${PHYSICS_TRACE_SUPPORT}
  LIBS fuzzball_server nlohmann_json::nlohmann_json)

fuzzball_add_gtest(server_physics_formulas_test
  SOURCES formulas_commands_test.cpp formulas_step_test.cpp
  LIBS fuzzball_physics)
