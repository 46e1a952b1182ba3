# Skill tests: each skill against the server's physics functions (fuzzball_physics).
fuzzball_add_gtest(skills_kick_test SOURCES kick_test.cpp LIBS fuzzball_skills fuzzball_physics)
fuzzball_add_gtest(skills_move_test SOURCES move_intercept_test.cpp LIBS fuzzball_skills fuzzball_physics)
fuzzball_add_gtest(skills_ball_test SOURCES ball_skills_test.cpp LIBS fuzzball_skills fuzzball_physics)
fuzzball_add_gtest(skills_tackle_test SOURCES tackle_test.cpp LIBS fuzzball_skills fuzzball_physics)
fuzzball_add_gtest(skills_pass_options_test SOURCES ball_options_test.cpp LIBS fuzzball_skills fuzzball_physics)
