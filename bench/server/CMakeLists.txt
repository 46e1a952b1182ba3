# fuzzball-bench-server: synch-mode throughput of fuzzball-server (and optionally another
# rcssserver-compatible binary) with 22 trivial clients.
add_executable(fuzzball-bench-server server_bench.cpp)
target_link_libraries(fuzzball-bench-server PRIVATE Threads::Threads)
add_dependencies(fuzzball-bench-server fuzzball-server)
