// Reading the rcssserver recordings in ../shared/rcss-traces for the physics tests: where the
// folder is, the parameters of a recording (its init burst), scenario.json inputs and the
// truth.jsonl ground truth.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace fuzzball::server::physics::testing {

// <shared>/rcss-traces, located by tests/core/shared_data.hpp (FUZZBALL_SHARED_DIR if set,
// else ../shared beside the source tree); nullopt when absent. Tests guard themselves with
// FUZZBALL_REQUIRE_RECORDINGS(), which fails instead of skipping in CI.
std::optional<std::string> tracesDir();

struct InitBurst {
    core::ServerParams sp;
    core::PlayerParams pp;
    std::vector<std::string> player_type_lines;  // verbatim, in order
};
// Parses the (server_param ...), (player_param ...) and (player_type ...) lines of a client
// log (tab-separated CYCLE / RECV / message). Error text in `error` when something fails.
std::optional<InitBurst> readInitBurst(const std::string& log_path, std::string* error);

struct TruthPlayer {
    char side = 'l';
    int unum = 0;
    bool goalie = false;
    int type = 0;
    double x = 0, y = 0, vx = 0, vy = 0, body = 0, neck = 0;  // degrees for the angles
    double stamina = 0, effort = 0, recovery = 0, capacity = 0;
    std::string flags;
};

struct TruthBall {
    double x = 0, y = 0, vx = 0, vy = 0;
};

struct TruthStep {
    bool present = true;  // false for steps the recording has no line for
    int step = 0;
    int time = 0;
    std::string playmode;
    TruthBall ball;
    std::vector<TruthPlayer> players;
    const TruthPlayer* find(char side, int unum) const;
};

struct ScenarioPlayer {
    std::string id;  // "l1"
    char side = 'l';
    int unum = 0;
    bool goalie = false;
};

struct Scenario {
    std::string name;
    std::string noise;
    int steps = 0;
    std::vector<ScenarioPlayer> players;
    std::map<std::string, std::string> team_names;  // "l" -> "TeamL"
    // commands[id][step] = literal command strings; id "trainer" for the trainer.
    std::map<std::string, std::map<int, std::vector<std::string>>> commands;
    std::vector<std::string> start;  // trainer commands of step 0 before commands.trainer[0]

    const std::vector<std::string>* commandsOf(const std::string& id, int step) const;
};

struct Recording {
    std::string dir;
    Scenario scenario;
    std::vector<TruthStep> truth;  // index = step (see TruthStep::present)
    InitBurst init;
};

std::optional<Recording> loadRecording(const std::string& scenario_dir, std::string* error);

}  // namespace fuzzball::server::physics::testing
