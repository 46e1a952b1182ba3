# tools/: small client-side utilities that depend on core only.
add_subdirectory(scripted_team)
add_subdirectory(rcg_stats)
