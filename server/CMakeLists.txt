# server/: fuzzball-server, an rcssserver-19-compatible simulator. Depends on core only.
add_subdirectory(physics)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/engine.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/engine.cmake)
endif()
