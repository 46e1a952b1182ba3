# The browser viewer's tests (Node's test runner + headless Chromium), run as one CTest test.
add_test(NAME viewer_tests COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_viewer.sh)
set_tests_properties(viewer_tests PROPERTIES TIMEOUT 600)
