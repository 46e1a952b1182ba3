// The chase claims heard by say (agent/player_brain.cpp): a chaser announces "c<cycles>",
// and a player who hears a teammate's better claim gives way. On the in-process
// fuzzball-server: our PlayerBrain (number 7) alone near a loose ball runs to it; the same
// with a far teammate (a scripted number 6) saying "c0" every cycle, he leaves it.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

// The nearest our number 7 came to the ball in 25 cycles of play_on.
double nearestApproach(bool teammate_claims) {
    test::InProcessGame game(test::noiselessSynchOptions(3));
    int claimer = -1;
    for (int u = 1; u <= 6; ++u) claimer = game.addScripted("Fuzzball", u == 1);
    test::addFieldPlayer(game, test::shippedTeamConfig());
    test::startPlayOnWithNumbersOneToSixAway(game);
    // Teammates 1-6 far from the ball, out of the chase; the ball loose 8 m from number 7.
    game.trainer("(move (player Fuzzball 7) -18 0 0)");
    game.trainer("(move (ball) -10 0)");
    const server::World& w = game.world();
    double nearest = 1e9;
    for (int c = 0; c < 25; ++c) {
        if (teammate_claims) game.scripted(claimer, "(say \"c0\")");
        game.cycle();
        nearest = std::min(nearest, (w.players[6].body.pos - w.ball.pos).norm());
    }
    return nearest;
}

TEST(AgentChaseClaim, AHeardBetterClaimMakesHimGiveWay) {
    const double alone = nearestApproach(false);
    const double claimed = nearestApproach(true);
    std::printf("number 7 came within %.2f m of the ball alone, %.2f m with a teammate's claim\n",
                alone, claimed);
    EXPECT_LT(alone, 1.5);  // he chased and reached it
    EXPECT_GT(claimed, 4.0);  // he gave way at once
}

}  // namespace
}  // namespace fuzzball
