// The second presser (agent/player_brain.cpp): with an opponent controlling the ball near
// our goal, the second best chaser stands roles.second_presser_block_m goal-side of the ball,
// on its line to our goal centre, blocking the shot, while the first chaser goes for the ball.
// On the in-process fuzzball-server, with two of our PlayerBrains near a scripted holder.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "agent/ball_roles.hpp"
#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

using test::findPlayer;

// Two of our players near a holder 18 m from our goal, who keeps the ball (the trainer puts
// it back at his feet every cycle): the second presser takes the spot second_presser_block_m
// goal-side of the ball, on its line to our goal centre. Returns the cycles either of them
// stood within 0.7 m of that spot.
int cyclesOnTheBlockSpot(double block_m) {
    agent::TeamConfig config = test::shippedTeamConfig();
    config.roles.second_presser_block_m = block_m;
    test::InProcessGame game(test::noiselessSynchOptions(5));
    for (int u = 1; u <= 6; ++u) game.addScripted("Fuzzball", u == 1);
    for (int k = 0; k < 2; ++k) test::addFieldPlayer(game, config);
    const int holder = game.addScripted("Them", false);
    EXPECT_TRUE(game.addTrainer());
    game.trainer("(start)");
    for (int c = 0; c < 3; ++c) game.cycle();
    game.trainer("(change_mode play_on)");
    for (int u = 1; u <= 6; ++u)
        game.trainer("(move (player Fuzzball " + std::to_string(u) + ") -40 " + std::to_string(-33 + u) + " 0)");
    game.trainer("(move (player Fuzzball 7) -30 -2 180)");
    game.trainer("(move (player Fuzzball 8) -33 6 -105)");
    game.trainer("(move (player Them 1) -34 0 180)");
    game.trainer("(move (ball) -34.7 0)");
    const server::World& w = game.world();
    int on_spot = 0;
    for (int c = 0; c < 20; ++c) {
        const core::Vec2 spot = agent::shotBlockSpot(w.ball.pos, 2.0);
        for (int u : {7, 8})
            if (const server::Player* p = findPlayer(w, 1, u); p && (p->body.pos - spot).norm() < 0.7) ++on_spot;
        game.scripted(holder, "(turn 0)");
        game.trainer("(move (ball) -34.7 0)");  // he keeps it, whoever kicks it
        game.cycle();
    }
    return on_spot;
}

TEST(AgentSecondPresser, BlocksTheShotLine) {
    const int blocking = cyclesOnTheBlockSpot(2.0);
    const int running = cyclesOnTheBlockSpot(0.0);
    std::printf("cycles on the block spot: %d with the block, %d without\n", blocking, running);
    EXPECT_GE(blocking, 3);
    EXPECT_EQ(running, 0);
}

}  // namespace
}  // namespace fuzzball
