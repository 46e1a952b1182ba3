// The referee tests' scenario: a Simulation driven in-process, three players a side and a
// trainer that sets up the situation (reference 5). Shared by the referee_*_test.cpp files.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "server/simulation.hpp"
#include "tests/server/recording_outbox.hpp"
#include "server/timer/timer.hpp"

namespace fuzzball::server::referee_test {

using core::PlayMode;

using testing::Recorder;

inline constexpr ClientId kTrainer = 100;
// Client ids: left players 1..n, right players 11+1..
inline ClientId leftId(int unum) { return unum; }
inline ClientId rightId(int unum) { return 20 + unum; }

class Scenario {
public:
    // Three players a side (number 1 the goalie); `with_right_team` false: TeamA alone.
    explicit Scenario(SimulationOptions o = options(), bool with_right_team = true)
        : sim_(o, out_), timer_(sim_) {
        for (int u = 1; u <= 3; ++u)
            sim_.connectPlayer(leftId(u), std::string("(init TeamA (version 19)") + (u == 1 ? " (goalie))" : ")"));
        for (int u = 1; u <= 3 && with_right_team; ++u)
            sim_.connectPlayer(rightId(u), std::string("(init TeamB (version 19)") + (u == 1 ? " (goalie))" : ")"));
        sim_.connectTrainer(kTrainer, "(init (version 19))");
        out_.got.clear();
    }
    static SimulationOptions options() {
        SimulationOptions o;
        o.write_logs = false;
        o.seed = 9;
        o.sp.synch_mode = true;
        o.sp.coach = true;
        o.sp.coach_w_referee = true;
        o.sp.player_rand = 0;
        o.sp.ball_rand = 0;
        o.sp.kick_rand = 0;
        o.pp.random_seed = 1;
        return o;
    }
    void trainer(const std::string& cmd) { sim_.receive(kTrainer, cmd + std::string(1, '\0')); }
    void player(ClientId id, const std::string& cmd) { sim_.receive(id, cmd + std::string(1, '\0')); }
    void cycle(int n = 1) {
        for (int i = 0; i < n; ++i) timer_.cycle();
    }
    // Referee messages heard by client `id` so far ("(hear T referee X)" -> "T X").
    std::vector<std::string> heard(ClientId id) {
        std::vector<std::string> r;
        for (const auto& m : out_.got[id]) {
            const size_t k = m.find(" referee ");
            if (m.rfind("(hear ", 0) == 0 && k != std::string::npos)
                r.push_back(m.substr(6, k - 6) + " " + m.substr(k + 9, m.size() - k - 10));
        }
        return r;
    }
    bool heardMessage(ClientId id, const std::string& msg) {
        for (const auto& h : heard(id))
            if (h.substr(h.find(' ') + 1) == msg) return true;
        return false;
    }
    // Every message the server sent to client `id` so far.
    const std::vector<std::string>& sent(ClientId id) { return out_.got[id]; }
    const World& world() const { return sim_.world(); }
    const Player& left(int u) const { return sim_.world().players[u - 1]; }
    const Player& right(int u) const { return sim_.world().players[11 + u - 1]; }
    Simulation& sim() { return sim_; }

private:
    Recorder out_;
    Simulation sim_;
    SteppedTimer timer_;
};

}  // namespace fuzzball::server::referee_test
