# The learned pass / dribble / shoot decision: part of fuzzball_agent, registered
# in agent/decision_factory.cpp as "learned"; config/learning.yaml configures it.
target_sources(fuzzball_agent PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/ball_features.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/learned_decision.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/learned_factory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/learning_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/outcome.cpp
)
target_link_libraries(fuzzball_agent PUBLIC fuzzball_learning)
