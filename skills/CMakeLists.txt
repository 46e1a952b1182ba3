# fuzzball_skills: CMU-style fundamental actions (turn, go to, intercept, kick to a point, hold,
# dribble, pass, shoot, clear, neck and view). Each returns commands; none sends anything.
add_library(fuzzball_skills STATIC
  ball_options.cpp
  ball_push.cpp
  body_ball.cpp
  body_intercept.cpp
  body_kick.cpp
  body_model.cpp
  body_tackle.cpp
  body_move.cpp
  neck_view.cpp
  world_view.cpp
)
target_include_directories(fuzzball_skills PUBLIC ${PROJECT_SOURCE_DIR})
# Skills read the world model's state structs (worldmodel/world_state.hpp, header only) through
# the WorldView snapshot; they need none of its code, so they link core only.
target_link_libraries(fuzzball_skills PUBLIC fuzzball_core fuzzball_worldmodel)
