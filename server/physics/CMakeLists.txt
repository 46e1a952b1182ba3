# fuzzball_physics: rcssserver 19 physics as pure functions (commands, step, collisions,
# stamina, heterogeneous types). Depends on core only.
add_library(fuzzball_physics STATIC
  collisions.cpp
  commands.cpp
  goal_posts.cpp
  legs.cpp
  movement.cpp
  player_types.cpp
  stamina.cpp
)
target_link_libraries(fuzzball_physics PUBLIC fuzzball_core)
