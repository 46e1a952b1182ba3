# fuzzball-bench-agent: CPU per player per cycle, decision step time and peak RSS of our
# players in a synch-mode game on fuzzball-server. Figures only (docs/team.md, "Figures").
add_executable(fuzzball-bench-agent agent_bench.cpp)
target_link_libraries(fuzzball-bench-agent PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
if(TARGET fuzzball-server)
  add_dependencies(fuzzball-bench-agent fuzzball-server fuzzball-player fuzzball-goalie)
endif()
