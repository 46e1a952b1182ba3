# Tests of the tools/ utilities that are not C++ (the C++ ones are covered by the server and
# agent suites). `ctest -L reliability` selects the relay's test with the lossy games.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME tools_lossy_relay
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lossy_relay_test.py
          ${PROJECT_SOURCE_DIR}/tools/lossy_relay/lossy_relay.py)
set_tests_properties(tools_lossy_relay PROPERTIES TIMEOUT 60 LABELS reliability)
