# The browser viewer's tests (Node's test runner + headless Chromium), run as one CTest test.
# Exit 77 (Skipped) when some could not run here; in CI (CI=true) those fail instead.
add_test(NAME viewer_tests COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_viewer.sh)
set_tests_properties(viewer_tests PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
# A whole game from fuzzball-server, read by the viewer's parser.
add_test(NAME viewer_server_game
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/server_game_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(viewer_server_game PROPERTIES TIMEOUT 600)
