// The second presser (agent/player_brain.cpp): with an opponent controlling the ball near
// our goal, the player (but the chaser) who first meets the holder's run at our goal goes
// to that meeting point and stands in his way, while the chaser goes for the ball. On the
// in-process fuzzball-server, with three of our PlayerBrains around a scripted holder.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "skills/world_view.hpp"
#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

using test::findPlayer;

// A holder 18 m from our goal dribbles at it (the ball 0.7 m in front of him), our chaser (7)
// and the second best chaser (8) behind him, a defender goal-side of him and off his line
// to our goal (9): returns the cycles the defender stood in the holder's way, on that line
// (within 0.5 m) and less than 3 m in front of the ball.
int cyclesInTheHoldersWay(const agent::TeamConfig& config) {
    test::InProcessGame game(test::noiselessSynchOptions(5));
    for (int u = 1; u <= 6; ++u) game.addScripted("Fuzzball", u == 1);
    for (int k = 0; k < 3; ++k) test::addFieldPlayer(game, config);
    const int holder = game.addScripted("Them", false);
    EXPECT_TRUE(game.addTrainer());
    game.trainer("(start)");
    for (int c = 0; c < 3; ++c) game.cycle();
    game.trainer("(change_mode play_on)");
    for (int u = 1; u <= 6; ++u)
        game.trainer("(move (player Fuzzball " + std::to_string(u) + ") -40 " + std::to_string(-33 + u) + " 0)");
    game.trainer("(move (player Fuzzball 7) -31 -1 180)");
    game.trainer("(move (player Fuzzball 8) -31 3 180)");
    game.trainer("(move (player Fuzzball 9) -45 -5 0)");
    game.trainer("(move (player Them 1) -34 0 180)");
    game.trainer("(move (ball) -34.7 0)");
    const server::World& w = game.world();
    const core::Vec2 goal = skills::WorldView::ourGoal();
    int in_the_way = 0;
    for (int c = 0; c < 14; ++c) {
        // He dribbles at our goal: runs, and the ball stays 0.7 m in front of him.
        const server::Player* h = findPlayer(w, server::Side::Right, 1);
        if (!h) break;
        game.scripted(holder, "(dash 60)");
        game.trainer("(move (ball) " + std::to_string(h->body.pos.x() - 0.7) + " " +
                     std::to_string(h->body.pos.y()) + ")");
        game.cycle();
        const server::Player* p = findPlayer(w, server::Side::Left, 9);
        if (!p) continue;
        const core::Vec2 to_goal = (goal - w.ball.pos).normalized();
        const core::Vec2 rel = p->body.pos - w.ball.pos;
        const double off_line = std::abs(rel.x() * to_goal.y() - rel.y() * to_goal.x());
        const double ahead = rel.dot(to_goal);
        if (off_line < 0.5 && ahead > 0.0 && ahead < 3.0) ++in_the_way;
    }
    return in_the_way;
}

TEST(AgentSecondPresser, StandsInTheHoldersRunToOurGoal) {
    agent::TeamConfig config = test::shippedTeamConfig();
    config.roles.second_presser_run_speed = 0.8;
    const int blocking = cyclesInTheHoldersWay(config);
    config.roles.second_presser_run_speed = 0.0;
    const int positioned = cyclesInTheHoldersWay(config);
    std::printf("cycles the goal-side defender stood in the holder's way: %d blocking his run, "
                "%d without a second presser\n", blocking, positioned);
    EXPECT_GE(blocking, 3);
    EXPECT_EQ(positioned, 0);
}

}  // namespace
}  // namespace fuzzball
