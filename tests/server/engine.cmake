# Server tests (all named server_*): in-process and UDP tests of the engine, the command
# parser, and the conformance replay of ../shared/rcss-traces through rcsstrace.
# Same as fuzzball_add_gtest, but the discovered names get the prefix server_ so that
# `ctest -R server_` selects the whole server suite.
add_executable(fuzzball_server_tests
  ${CMAKE_CURRENT_LIST_DIR}/command_parser_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/command_slots_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulation_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reliability_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/synch_timer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/real_time_timer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol_version_test.cpp)
target_link_libraries(fuzzball_server_tests PRIVATE fuzzball_server GTest::gtest GTest::gtest_main
  Threads::Threads)
set_target_properties(fuzzball_server_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_compile_definitions(fuzzball_server_tests PRIVATE
  FUZZBALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FUZZBALL_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(fuzzball_server_tests TEST_PREFIX server_ DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)

# Referee, game flow, logs, monitor: suites named game_*, referee_*, log_*,
# monitor_* so that the discovered tests read server_game_..., server_referee_... .
add_executable(fuzzball_referee_tests
  ${CMAKE_CURRENT_LIST_DIR}/scripted_match.cpp
  ${CMAKE_CURRENT_LIST_DIR}/game_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/determinism_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee_restarts_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee_time_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee_goalie_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee_offside_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee_fouls_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee_illegal_defense_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee_keepaway_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/monitor_test.cpp)
target_include_directories(fuzzball_referee_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_referee_tests PRIVATE fuzzball_server fuzzball_scripted
  nlohmann_json::nlohmann_json ZLIB::ZLIB GTest::gtest
  GTest::gtest_main Threads::Threads)
set_target_properties(fuzzball_referee_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_compile_definitions(fuzzball_referee_tests PRIVATE
  FUZZBALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FUZZBALL_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(fuzzball_referee_tests TEST_PREFIX server_ DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900)

# Python runs the conformance replay: without it those tests would silently not exist, so it
# is required (scripts/setup.sh installs it).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT Python3_Interpreter_FOUND)
  message(FATAL_ERROR "Python 3 not found: it runs the server conformance tests "
                      "(tests/server/conformance.py); install it, e.g. with scripts/setup.sh")
endif()
# ../shared/rcss-traces, then the repository's own recordings (tests/data/rcss-traces).
set(_scenarios dash_straight dash_variants goalie_catch kick_power noisy_long noisy_play
    noisy_walk stamina_long tackle turn_inertia turn_neck_view
    player_collisions post_collision referee_sequence offside_placement tackle_fouls
    free_kick_faults back_passes halves last_touch goalie_holding restart_spots
    proper_goal_kicks protocol_v15 protocol_v16 protocol_v17 extra_time_penalties penalty_fouls
    penalty_saves illegal_defense wind wind_calm keepaway trainer_say online_coach_say
    second_yellow red_cards drop_ball_off ball_stuck_off)
set(_port 17100)
foreach(scn ${_scenarios})
  add_test(NAME server_conformance_${scn}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/conformance.py
            --server $<TARGET_FILE:fuzzball-server> --port ${_port} ${scn})
  set_tests_properties(server_conformance_${scn} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  math(EXPR _port "${_port} + 40")
endforeach()

# The fuzzball-server binary from outside: command-line errors and shutdown by signal.
add_test(NAME server_cli_unknown_option
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/server_cli_test.py
          --server $<TARGET_FILE:fuzzball-server> unknown-option)
foreach(sig INT TERM)
  add_test(NAME server_cli_logs_closed_on_sig${sig}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/server_cli_test.py
            --server $<TARGET_FILE:fuzzball-server> signal ${sig})
endforeach()
set_tests_properties(server_cli_unknown_option server_cli_logs_closed_on_sigINT
  server_cli_logs_closed_on_sigTERM PROPERTIES TIMEOUT 120)

# Without the shared folder the recording-based tests fail in CI and skip elsewhere.
add_test(NAME server_recordings_missing_in_ci
  COMMAND ${CMAKE_CURRENT_LIST_DIR}/recordings_in_ci_test.sh $<TARGET_FILE:server_physics_replay_test>
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/conformance.py $<TARGET_FILE:fuzzball-server>)
set_tests_properties(server_recordings_missing_in_ci PROPERTIES TIMEOUT 60)
