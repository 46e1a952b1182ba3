// Test helpers: truth.jsonl of the recordings (per time: ball and every player, global
// coordinates, degrees as recorded). Where ../shared is: tests/core/shared_data.hpp.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/core/shared_data.hpp"

namespace fuzzball::wm::test {

struct TruthPlayer {
    double x = 0, y = 0, vx = 0, vy = 0, body_deg = 0, neck_deg = 0;
    bool goalie = false;
};

struct TruthCycle {
    double bx = 0, by = 0, bvx = 0, bvy = 0;
    std::map<std::pair<char, int>, TruthPlayer> players;  // (side, unum)
};

inline std::map<int, TruthCycle> loadTruth(const std::filesystem::path& file) {
    std::map<int, TruthCycle> out;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const auto j = nlohmann::json::parse(line);
        TruthCycle c;
        const auto& b = j.at("ball");
        c.bx = b.at("x");
        c.by = b.at("y");
        c.bvx = b.at("vx");
        c.bvy = b.at("vy");
        for (const auto& p : j.at("players")) {
            TruthPlayer t;
            t.x = p.at("x");
            t.y = p.at("y");
            t.vx = p.at("vx");
            t.vy = p.at("vy");
            t.body_deg = p.at("body");
            t.neck_deg = p.at("neck");
            t.goalie = p.at("goalie");
            const std::string side = p.at("side");
            c.players[{side[0], p.at("unum").get<int>()}] = t;
        }
        out[j.at("time").get<int>()] = std::move(c);
    }
    return out;
}

// Times from which the trainer's `(move (ball) ...)` of scenario.json shows: such a jump is no
// physics, so no model can follow it until it sees the ball again.
inline std::vector<int> trainerBallMoves(const std::filesystem::path& scenario) {
    std::vector<int> out;
    std::ifstream in(scenario);
    if (!in) return out;
    const auto j = nlohmann::json::parse(in);
    if (!j.contains("commands") || !j["commands"].contains("trainer")) return out;
    for (const auto& [step, cmds] : j["commands"]["trainer"].items()) {
        for (const auto& c : cmds) {
            if (c.get<std::string>().rfind("(move (ball)", 0) == 0) out.push_back(std::stoi(step) + 1);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace fuzzball::wm::test
