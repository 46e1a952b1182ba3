// Shared set-up of the in-process field-player drills (chase claims, pressing): a noiseless
// synch-mode game on fuzzball-server with Fuzzball's PlayerBrains (if-else decision) added
// from a team configuration, and scripted players found by side and number.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "agent/decision.hpp"
#include "agent/player_brain.hpp"
#include "agent/team_config.hpp"
#include "tests/agent/inprocess_game.hpp"

namespace fuzzball::test {

// Noise off, no drop ball, no logs: the drill's moves decide everything.
inline server::SimulationOptions noiselessSynchOptions(unsigned seed) {
    server::SimulationOptions opt;
    opt.sp.coach = true;
    opt.sp.synch_mode = true;
    opt.sp.drop_ball_time = 1000;
    opt.sp.player_rand = 0.0;
    opt.sp.ball_rand = 0.0;
    opt.sp.kick_rand = 0.0;
    opt.write_logs = false;
    opt.seed = seed;
    return opt;
}

// The shipped config/team.yaml (the test fails if it does not load).
inline agent::TeamConfig shippedTeamConfig() {
    auto config = agent::loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
    EXPECT_TRUE(config) << (config ? "" : config.error().message);
    return config ? *config : agent::TeamConfig{};
}

// One of our field players, a PlayerBrain with `config`; returns its client id.
inline int addFieldPlayer(InProcessGame& game, const agent::TeamConfig& config) {
    agent::AgentSetup setup;
    setup.config = config;
    setup.team = "Fuzzball";
    const int id = game.addPlayer("Fuzzball", false, [setup](const core::msg::InitReply& init) {
        auto d = agent::makeDecision("baseline", setup.config, init.unum);
        EXPECT_TRUE(d);
        return std::make_unique<agent::PlayerBrain>(setup, init, std::move(*d));
    });
    EXPECT_GT(id, 0);
    return id;
}

// The trainer starts the game and sets play_on, and moves our scripted numbers 1-6 out of
// the drill, to x = -45 down the left (y = -25, -20, ... 5).
inline void startPlayOnWithNumbersOneToSixAway(InProcessGame& game) {
    EXPECT_TRUE(game.addTrainer());
    game.trainer("(start)");
    for (int c = 0; c < 3; ++c) game.cycle();
    game.trainer("(change_mode play_on)");
    for (int u = 1; u <= 6; ++u)
        game.trainer("(move (player Fuzzball " + std::to_string(u) + ") -45 " +
                     std::to_string(-30 + 5 * u) + " 0)");
}

inline const server::Player* findPlayer(const server::World& w, server::Side side, int unum) {
    for (const server::Player& p : w.players)
        if (p.enabled && p.side == side && p.unum == unum) return &p;
    return nullptr;
}

}  // namespace fuzzball::test
