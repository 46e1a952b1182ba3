# fuzzball_agent: the client runtime (UDP, cycle loop, action effector, exits) and the field
# player's layers (deliberator, positioning FLC and formation, roles, set plays, the Decision
# interface with the baseline). fuzzball-player is its executable.
add_library(fuzzball_agent STATIC
  action_effector.cpp
  agent_base.cpp
  ball_fallback.cpp
  ball_roles.cpp
  baseline_decision.cpp
  client.cpp
  config_search.cpp
  decision_factory.cpp
  formation.cpp
  log.cpp
  marking.cpp
  get_open.cpp
  play_situation.cpp
  player_app.cpp
  player_brain.cpp
  positioning_flc.cpp
  set_plays.cpp
  team_config.cpp
  yaml_reader.cpp
)
target_include_directories(fuzzball_agent PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_agent PUBLIC fuzzball_skills fuzzball_worldmodel fuzzball_core
  Boost::boost yaml-cpp spdlog::spdlog CLI11::CLI11 Threads::Threads)

add_executable(fuzzball-player apps/player_main.cpp)
target_link_libraries(fuzzball-player PRIVATE fuzzball_agent)
add_subdirectory(learned)
