# The installed tree on its own: install, move, run a short game from there.
add_test(NAME install_short_game
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(install_short_game PROPERTIES LABELS install TIMEOUT 400)
