# fuzzball_core: the protocol both sides speak (messages, commands, parameters, geometry).
add_library(fuzzball_core STATIC
  field.cpp
  number_format.cpp
  params.cpp
  play_mode.cpp
  sexp.cpp
  tackle_rule.cpp
)
target_include_directories(fuzzball_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_core PUBLIC Eigen3::Eigen)
# Server-to-client message parsers (messages/) and client commands (commands/) add their
# sources to fuzzball_core from their own folders.
foreach(sub messages commands rcg)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
