# Reader of text game logs (.rcg ULG5 / ULG6), added to fuzzball_core.
target_sources(fuzzball_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/rcg_reader.cpp
)
