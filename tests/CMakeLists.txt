# Tests per layer: tests/<layer>/ mirrors the source tree.
foreach(layer core server worldmodel skills learning agent goalie coach viewer learned tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
add_subdirectory(scripts)
