# fuzzball_coach: the online coach (heterogeneous player types by role) on the agent's
# client runtime; fuzzball-coach its executable.
add_library(fuzzball_coach STATIC
  coach_app.cpp
  coach_brain.cpp
  coach_config.cpp
  type_assignment.cpp
  type_metrics.cpp
)
target_include_directories(fuzzball_coach PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_coach PUBLIC fuzzball_agent)

add_executable(fuzzball-coach apps/coach_main.cpp)
target_link_libraries(fuzzball-coach PRIVATE fuzzball_coach)
