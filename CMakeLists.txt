# Fuzzball: RoboCup Soccer Simulation 2D team and research platform.
# One library per folder; dependencies point one way:
#   server -> core;  worldmodel -> core;  skills -> worldmodel;  learning -> (nothing soccer);
#   agent / goalie -> skills, worldmodel, learning.  The agent never links the server.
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
foreach(layer core server worldmodel skills learning agent goalie)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
set(fuzzball_extra_dirs tools fuzz)
if(FUZZBALL_BUILD_TESTS)
  list(APPEND fuzzball_extra_dirs tests bench)
endif()
foreach(dir ${fuzzball_extra_dirs})
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
