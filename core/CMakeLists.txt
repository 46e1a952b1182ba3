# fuzzball_core: the protocol both sides speak (messages, commands, parameters, geometry).
add_library(fuzzball_core STATIC
  field.cpp
  number_format.cpp
  params.cpp
  play_mode.cpp
  sexp.cpp
)
target_include_directories(fuzzball_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_core PUBLIC Eigen3::Eigen)
