# Benchmarks: figures printed, never asserted. One subfolder per layer.
foreach(layer core server learning agent)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
