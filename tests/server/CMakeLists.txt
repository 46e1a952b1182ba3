# Server tests: physics/ (pure physics against the recordings) and the rest (engine.cmake).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/CMakeLists.txt)
  add_subdirectory(physics)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/engine.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/engine.cmake)
endif()
