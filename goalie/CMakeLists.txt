# fuzzball_goalie: the goalie's behaviour on the agent runtime; fuzzball-goalie its executable.
add_library(fuzzball_goalie STATIC goalie_brain.cpp)
target_include_directories(fuzzball_goalie PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_goalie PUBLIC fuzzball_agent)

add_executable(fuzzball-goalie apps/goalie_main.cpp)
target_link_libraries(fuzzball-goalie PRIVATE fuzzball_goalie)
