# Tests of the core library: S-expression reader, parameters, server-message parsers (unit,
# malformed input, every recorded line of ../shared/rcss-traces) and the rcg reader.
fuzzball_add_gtest(core_sexp_test SOURCES sexp_test.cpp LIBS fuzzball_core)
fuzzball_add_gtest(core_params_test SOURCES params_test.cpp LIBS fuzzball_core)
fuzzball_add_gtest(core_messages_test SOURCES messages_test.cpp LIBS fuzzball_core)
fuzzball_add_gtest(core_team_say_test SOURCES team_say_test.cpp LIBS fuzzball_core)
fuzzball_add_gtest(core_malformed_test SOURCES malformed_test.cpp LIBS fuzzball_core)
fuzzball_add_gtest(core_trace_walk_test SOURCES trace_walk_test.cpp
                   LIBS fuzzball_core nlohmann_json::nlohmann_json)
fuzzball_add_gtest(core_rcg_test SOURCES rcg_test.cpp LIBS fuzzball_core nlohmann_json::nlohmann_json)
