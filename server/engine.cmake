# The embedded server: fuzzball_server (library, usable in-process by tests) and the
# fuzzball-server executable. Pure physics comes from server/physics (fuzzball_physics).
add_library(fuzzball_server STATIC
  ${CMAKE_CURRENT_LIST_DIR}/world/world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/referee.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/rules.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/placement.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/time_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/penalty_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/catch_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/foul_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/free_kick_fault_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/illegal_defense_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/referee/keepaway_rule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sensors/body_sensor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sensors/visual_sensor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sensors/audio.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sensors/global_view.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol/coach_goalie.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol/coach_say.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol/online_coach.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol/handshake.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol/player_commands.cpp
  ${CMAKE_CURRENT_LIST_DIR}/protocol/trainer_commands.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log/log_files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log/log_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log/rcg_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log/rcl_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/monitor/monitor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/net/udp_server.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timer/timer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timer/visual_clock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/step.cpp
  ${CMAKE_CURRENT_LIST_DIR}/game_flow.cpp
)
target_link_libraries(fuzzball_server PUBLIC fuzzball_core fuzzball_physics Boost::boost
  spdlog::spdlog Threads::Threads ZLIB::ZLIB)

add_executable(fuzzball-server ${CMAKE_CURRENT_LIST_DIR}/main.cpp)
target_link_libraries(fuzzball-server PRIVATE fuzzball_server)
