# Server-to-client message parsers (added to fuzzball_core): one file per message family and
# the dispatcher parseServerMessage().
target_sources(fuzzball_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/common.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/list_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/replies.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/see.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sense_body.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hear.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fullstate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/global_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/server_message.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/team_say.cpp
)
