// The pass call (agent/player_brain.cpp, roles.pass_call_cycles): a passer says "p<unum>",
// and the receiver goes for the ball although a teammate stands nearer it. On the
// in-process fuzzball-server: our PlayerBrain (number 7) 8 m from a loose ball, a scripted
// teammate (number 6) 1.4 m from it, who says "p7" once.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

// The nearest our number 7 came to the ball in 20 cycles of play_on.
double nearestApproach(bool called, int pass_call_cycles) {
    test::InProcessGame game(test::noiselessSynchOptions(5));
    int passer = -1;
    for (int u = 1; u <= 6; ++u) passer = game.addScripted("Fuzzball", u == 1);
    agent::TeamConfig config = test::shippedTeamConfig();
    config.roles.pass_call_cycles = pass_call_cycles;
    test::addFieldPlayer(game, config);
    test::startPlayOnWithNumbersOneToSixAway(game);
    game.trainer("(move (player Fuzzball 6) -11 1 0)");
    game.trainer("(move (player Fuzzball 7) -18 0 0)");
    game.trainer("(move (ball) -10 0)");
    const server::World& w = game.world();
    double nearest = 1e9;
    for (int c = 0; c < 20; ++c) {
        if (called && c == 2) game.scripted(passer, "(say \"p7\")");
        game.cycle();
        nearest = std::min(nearest, (w.players[6].body.pos - w.ball.pos).norm());
    }
    return nearest;
}

TEST(AgentPassCall, TheNamedReceiverGoesForTheBall) {
    const double silent = nearestApproach(false, 15);
    const double called = nearestApproach(true, 15);
    const double off = nearestApproach(true, 0);
    std::printf("number 7 came within %.2f m of the ball without a call, %.2f m called, "
                "%.2f m called with the calls off\n", silent, called, off);
    EXPECT_GT(silent, 4.0);  // the nearer teammate's ball
    EXPECT_LT(called, 1.5);  // he went for it
    EXPECT_GT(off, 4.0);
}

}  // namespace
}  // namespace fuzzball
