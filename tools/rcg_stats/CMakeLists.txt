# fuzzball-rcg-stats: one game log's strength figures (goals, shots, possession, clumping,
# goalie saves, stamina) for scripts/strength.sh.
add_library(fuzzball_rcg_stats STATIC rcg_stats.cpp)
target_include_directories(fuzzball_rcg_stats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzball_rcg_stats PUBLIC fuzzball_core)

add_executable(fuzzball-rcg-stats main.cpp)
target_link_libraries(fuzzball-rcg-stats PRIVATE fuzzball_rcg_stats CLI11::CLI11)
