# World-model tests: accuracy on the rcssserver 19 recordings, and unit tests.
fuzzball_add_gtest(worldmodel_accuracy_test SOURCES accuracy_test.cpp
  LIBS fuzzball_worldmodel nlohmann_json::nlohmann_json)
fuzzball_add_gtest(worldmodel_unit_test SOURCES localization_test.cpp ball_test.cpp intercept_test.cpp
  player_tracker_test.cpp world_model_test.cpp self_tracker_test.cpp
  LIBS fuzzball_worldmodel fuzzball_server)  # the server's visual sensor makes the test sees
