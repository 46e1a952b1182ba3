# fuzzball-scripted-team: N simple scripted players (chase the ball, kick toward the goal)
# in one process. Plays the other side until the real team exists, and drives server tests.
add_library(fuzzball_scripted STATIC scripted_player.cpp scripted_team.cpp)
target_include_directories(fuzzball_scripted PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_scripted PUBLIC fuzzball_core Boost::boost spdlog::spdlog Threads::Threads)

add_executable(fuzzball-scripted-team main.cpp)
target_link_libraries(fuzzball-scripted-team PRIVATE fuzzball_scripted CLI11::CLI11)
