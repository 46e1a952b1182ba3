# Agent tests: runtime pieces, configuration, FLC and formation, decisions and roles; set
# plays and whole games on fuzzball-server.
fuzzball_add_gtest(agent_runtime_test SOURCES runtime_test.cpp LIBS fuzzball_agent)
fuzzball_add_gtest(agent_flc_test SOURCES flc_test.cpp LIBS fuzzball_agent)
fuzzball_add_gtest(agent_config_test SOURCES config_test.cpp LIBS fuzzball_agent)
# Where team.yaml is found (the search order), on fake trees and on the built player.
fuzzball_add_gtest(agent_config_search_test SOURCES config_search_test.cpp LIBS fuzzball_agent)
add_dependencies(agent_config_search_test fuzzball-player)
fuzzball_add_gtest(agent_set_plays_test SOURCES set_plays_test.cpp LIBS fuzzball_agent)
# The client runtime against a fake UDP server on loopback.
fuzzball_add_gtest(agent_client_test SOURCES client_test.cpp LIBS fuzzball_agent)
# The chase claims heard by say, on the in-process server.
if(TARGET fuzzball_server)
  fuzzball_add_gtest(agent_chase_claim_test SOURCES chase_claim_test.cpp
    LIBS fuzzball_agent fuzzball_server)
  # A passer's call: the named receiver goes for the ball.
  fuzzball_add_gtest(agent_pass_call_test SOURCES pass_call_test.cpp
    LIBS fuzzball_agent fuzzball_server)
  # Kicks and claims that carry the ball, heard where the server has it.
  fuzzball_add_gtest(agent_ball_words_test SOURCES ball_words_test.cpp
    LIBS fuzzball_agent fuzzball_server)
  # The focus point on the ball: the ball measured better.
  fuzzball_add_gtest(agent_focus_test SOURCES focus_test.cpp
    LIBS fuzzball_agent fuzzball_server)
  # The client at protocols 15-19 over loopback UDP against the server's own code.
  fuzzball_add_gtest(agent_client_protocol_test SOURCES client_protocol_test.cpp
    LIBS fuzzball_agent fuzzball_server)
  # The second presser's block, on the in-process server.
  fuzzball_add_gtest(agent_second_presser_test SOURCES second_presser_test.cpp
    LIBS fuzzball_agent fuzzball_server)
endif()
# Whole games from the built binaries (skipped when fuzzball-server is not built).
fuzzball_add_gtest(agent_game_test SOURCES whole_game_test.cpp LIBS fuzzball_core)
if(TARGET fuzzball-server)
  add_dependencies(agent_game_test fuzzball-player fuzzball-goalie fuzzball-server)
endif()
if(TARGET fuzzball-scripted-team)
  add_dependencies(agent_game_test fuzzball-scripted-team)
endif()
# ... and with the binaries missing: a failure naming them in CI, a skip outside.
add_test(NAME agent_game_missing_binaries_in_ci
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/game_test_in_ci.sh $<TARGET_FILE:agent_game_test>)
set_tests_properties(agent_game_missing_binaries_in_ci PROPERTIES TIMEOUT 60)
# scripts/strength.sh end to end: one short game against the scripted baseline (no peers).
add_test(NAME agent_strength_script
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/strength_script_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(agent_strength_script PROPERTIES TIMEOUT 600)
# strength.sh closes the server when the opponent leaves without (bye).
add_test(NAME agent_strength_silent_opponent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/strength_silent_opponent_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(agent_strength_silent_opponent PROPERTIES TIMEOUT 300)
# Reliability (`ctest -L reliability`): the server going away, SIGTERM to start.sh, and
# real-time games through tools/lossy_relay at 10 % and 30 % loss each way.
add_test(NAME agent_server_gone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/server_gone_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
# Exit statuses: fuzzball-player and start.sh with no server (1), start.sh -n.
add_test(NAME agent_exit_status
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exit_status_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(agent_exit_status PROPERTIES TIMEOUT 180)
add_test(NAME agent_start_sigterm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/start_sigterm_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
# 1200 cycles at 10 %: the team must win on goals, and in 600 it scores too few for that to be
# sure (docs/server.md has the scores of both lengths).
add_test(NAME agent_lossy_game_10
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lossy_game_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin 0.1 win 60)
add_test(NAME agent_lossy_game_30
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lossy_game_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin 0.3 finish 10)
set_tests_properties(agent_server_gone agent_start_sigterm PROPERTIES TIMEOUT 90 LABELS reliability)
# Real time: alone on the machine, or a loaded CPU makes the players miss cycles.
set_tests_properties(agent_lossy_game_10 agent_lossy_game_30 PROPERTIES TIMEOUT 260
                     LABELS reliability RUN_SERIAL TRUE)
