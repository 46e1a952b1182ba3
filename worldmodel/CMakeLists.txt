# fuzzball_worldmodel: the player's state of the game, built from server messages only.
add_library(fuzzball_worldmodel STATIC
  ball_tracker.cpp
  intercept.cpp
  intercept_table.cpp
  observation_model.cpp
  player_tracker.cpp
  seen_object.cpp
  self_localizer.cpp
  self_tracker.cpp
  trace_replay.cpp
  world_model.cpp
  world_model_queries.cpp
)
target_include_directories(fuzzball_worldmodel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_worldmodel PUBLIC fuzzball_core Eigen3::Eigen)

add_executable(fuzzball-wm-replay apps/wm_replay_main.cpp)
target_link_libraries(fuzzball-wm-replay PRIVATE fuzzball_worldmodel nlohmann_json::nlohmann_json CLI11::CLI11)
