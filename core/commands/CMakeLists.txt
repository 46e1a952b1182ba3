# Player and trainer commands: types, parser and builders (added to fuzzball_core).
target_sources(fuzzball_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/command_split.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/player_command_parser.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/player_command_format.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trainer_command.cpp
)
