# Fuzzball: RoboCup Soccer Simulation 2D team and research platform.
# One library per folder; dependencies point one way:
#   server -> core;  worldmodel -> core;  skills -> worldmodel;  learning -> (nothing soccer);
#   agent / goalie -> skills, worldmodel, learning;  coach -> agent (its client runtime).
#   The agent never links the server.
cmake_minimum_required(VERSION 3.20)
project(Fuzzball VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every executable lands in build/bin, every library in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(FUZZBALL_WERROR "Treat warnings as errors" OFF)
option(FUZZBALL_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(FUZZBALL_BUILD_TESTS "Build the tests and benchmarks" ON)
add_compile_options(-Wall -Wextra -Wpedantic)
if(FUZZBALL_WERROR)
  add_compile_options(-Werror)
endif()
# -DFUZZBALL_SANITIZE=address,undefined: every target (libraries, programs, tests) built and
# linked with those sanitizers; any UndefinedBehaviorSanitizer report aborts the program.
set(FUZZBALL_SANITIZE "" CACHE STRING
    "Comma-separated sanitizers for every target: address, undefined, leak, thread (empty: none)")
if(FUZZBALL_SANITIZE)
  string(REPLACE "," ";" fuzzball_sanitizers "${FUZZBALL_SANITIZE}")
  foreach(s ${fuzzball_sanitizers})
    if(NOT s MATCHES "^(address|undefined|leak|thread)$")
      message(FATAL_ERROR "FUZZBALL_SANITIZE: unknown sanitizer '${s}' in '${FUZZBALL_SANITIZE}' "
                          "(known: address, undefined, leak, thread)")
    endif()
  endforeach()
  if("thread" IN_LIST fuzzball_sanitizers AND
     ("address" IN_LIST fuzzball_sanitizers OR "leak" IN_LIST fuzzball_sanitizers))
    message(FATAL_ERROR "FUZZBALL_SANITIZE: thread cannot be combined with address or leak "
                        "('${FUZZBALL_SANITIZE}')")
  endif()
  add_compile_options(-fsanitize=${FUZZBALL_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FUZZBALL_SANITIZE})
  if("undefined" IN_LIST fuzzball_sanitizers)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

# Marks this folder as a build tree of this source tree: a program run from BUILD/bin falls
# back to the source tree's config/ (agent/config_search.hpp). Never installed.
file(WRITE ${CMAKE_BINARY_DIR}/fuzzball-source-dir "${PROJECT_SOURCE_DIR}\n")

# Third-party parts, all from Debian packages (scripts/setup.sh installs them).
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)                 # Asio (header-only)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

enable_testing()
include(GoogleTest)

# fuzzball_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2)
# Builds a GoogleTest binary and registers each of its tests with CTest.
function(fuzzball_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FUZZBALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FUZZBALL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Layers, bottom-up. A folder joins the build once it has a CMakeLists.txt.
foreach(layer core server worldmodel skills learning agent goalie coach)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
set(fuzzball_extra_dirs tools fuzz)
if(FUZZBALL_BUILD_TESTS)
  list(APPEND fuzzball_extra_dirs tests tests/install bench)
endif()
foreach(dir ${fuzzball_extra_dirs})
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# ---- Install and package -------------------------------------------------------------
# `cmake --install build --prefix P` gives a tree that runs without the source tree:
#   P/bin/            the programs and the `fuzzball` front end
#   P/share/fuzzball/ config/, scripts/, viewer/ (no node_modules, no tests), LICENSE, docs
# The scripts locate everything from their own folder (ROOT = scripts/..) and look for the
# binaries in ROOT/build/bin, so share/fuzzball/build/bin is a relative link to P/bin: the
# tree stays relocatable and the scripts work unchanged. docs/install.md has the details.
include(GNUInstallDirs)
set(FUZZBALL_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/fuzzball)

set(fuzzball_programs fuzzball-server fuzzball-player fuzzball-goalie fuzzball-coach fuzzball-scripted-team
    fuzzball_wss fuzzball_tileworld fuzzball-wm-replay fuzzball-rcg-stats)
foreach(program ${fuzzball_programs})
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
install(PROGRAMS scripts/fuzzball DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY config/ DESTINATION ${FUZZBALL_SHARE_DIR}/config)
# The scripts a user runs and their helpers. setup.sh, test.sh, slurm_local.sh and the
# viewer's setup/test scripts build or test a checkout, and snapshot.sh needs the viewer's
# npm dev-dependency (node_modules is not installed): they stay in the checkout.
install(PROGRAMS scripts/match.sh scripts/start.sh scripts/train.sh scripts/experiment.sh
        scripts/plot_training.sh scripts/view.sh scripts/strength.sh
        scripts/campaign.py scripts/strength_summary.py scripts/compare_strength.py
        scripts/ensure_packages.sh
        DESTINATION ${FUZZBALL_SHARE_DIR}/scripts)
# match.sh always runs ROOT/scripts/setup.sh first (to install packages and build); in an
# installed tree the package manager did the first and nothing is left to build, so the
# installed setup.sh only checks that the programs are there.
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/install-layout/setup.sh @ONLY CONTENT [=[
#!/usr/bin/env bash
# Installed Fuzzball: the programs are already built and installed; nothing to set up.
# (A source checkout's scripts/setup.sh installs the build dependencies and builds.)
set -euo pipefail
bin="$(cd "$(dirname "${BASH_SOURCE[0]}")/../build/bin" && pwd)"
for p in fuzzball-server fuzzball-player fuzzball-goalie fuzzball-scripted-team; do
  [ -x "$bin/$p" ] || { echo "setup: $bin/$p is missing; reinstall Fuzzball" >&2; exit 1; }
done
]=])
install(PROGRAMS ${CMAKE_BINARY_DIR}/install-layout/setup.sh DESTINATION ${FUZZBALL_SHARE_DIR}/scripts)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/install-layout/build)
file(RELATIVE_PATH fuzzball_bin_from_share
     ${CMAKE_INSTALL_PREFIX}/${FUZZBALL_SHARE_DIR}/build ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR})
file(CREATE_LINK ${fuzzball_bin_from_share} ${CMAKE_BINARY_DIR}/install-layout/build/bin SYMBOLIC)
install(FILES ${CMAKE_BINARY_DIR}/install-layout/build/bin DESTINATION ${FUZZBALL_SHARE_DIR}/build)

install(FILES viewer/index.html viewer/style.css viewer/serve.mjs viewer/snapshot.mjs
        viewer/package.json viewer/package-lock.json DESTINATION ${FUZZBALL_SHARE_DIR}/viewer)
install(DIRECTORY viewer/js viewer/node DESTINATION ${FUZZBALL_SHARE_DIR}/viewer)
install(FILES LICENSE README.md DESTINATION ${FUZZBALL_SHARE_DIR})
install(DIRECTORY docs/ DESTINATION ${FUZZBALL_SHARE_DIR}/docs)

# `cpack -G DEB` in the build folder: fuzzball_VERSION_ARCH.deb for
# `apt-get install ./fuzzball_*.deb`. The library dependencies come from dpkg-shlibdeps;
# the rest are what the scripts call at run time.
set(CPACK_PACKAGE_NAME fuzzball)
set(CPACK_PACKAGE_VENDOR "The Fuzzball developers")
set(CPACK_PACKAGE_CONTACT "The Fuzzball developers <fuzzball@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "RoboCup Soccer Simulation 2D team, learning platform and rcssserver-compatible server")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION games)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "bash, gawk | mawk, gzip, util-linux")
# python3-yaml reads experiment campaigns, parallel plays training runs at once.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, nodejs, python3, python3-yaml, parallel")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "chromium")
include(CPack)
