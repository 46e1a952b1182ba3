# fuzzball_learning: fuzzy state aggregation, the Q / PHC / WoLF / PD-WoLF learners,
# saved vectors, weighted strategy sharing and the Tileworld experiment.
# No soccer dependency: nothing from core/ or server/.
add_library(fuzzball_learning
  activity_vectors.cpp
  atomic_file.cpp
  fsa_math.cpp
  fuzzy_state_space.cpp
  fuzzy_variable.cpp
  learner.cpp
  learner_factory.cpp
  learner_params.cpp
  log.cpp
  phc_learner.cpp
  q_learner.cpp
  tileworld.cpp
  tileworld_experiment.cpp
  tileworld_report.cpp
  vector_file.cpp
  wss.cpp
  wss_tool.cpp
)
target_include_directories(fuzzball_learning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_learning
  PUBLIC spdlog::spdlog
  PRIVATE yaml-cpp Threads::Threads)

add_executable(fuzzball_wss apps/wss_main.cpp)
target_link_libraries(fuzzball_wss PRIVATE fuzzball_learning CLI11::CLI11)
set_target_properties(fuzzball_wss PROPERTIES OUTPUT_NAME fuzzball-wss)

add_executable(fuzzball_tileworld apps/tileworld_main.cpp)
target_link_libraries(fuzzball_tileworld PRIVATE fuzzball_learning CLI11::CLI11)
set_target_properties(fuzzball_tileworld PROPERTIES OUTPUT_NAME fuzzball-tileworld)
