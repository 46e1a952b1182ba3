// Pressing a ball holder (agent/player_brain.cpp): the chaser who cannot reach the ball
// before the opponent controlling it gets goal-side of the ball and tackles from there
// (roles.press_goal_side_m). On the in-process fuzzball-server: a scripted opponent holds
// the ball 20 m from our goal, facing it; our PlayerBrain number 7 comes from upfield of
// him. Running at the ball he ends behind the holder, who stands between him and the ball;
// pressing, he goes round to the goal side and tackles.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "agent/ball_roles.hpp"
#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

using test::findPlayer;

struct Outcome {
    int goal_side_cycles = 0;  // cycles number 7 stood between ball and goal, within 2 m
    int tackles = 0;
};

Outcome pressAHolder(double press_m) {
    agent::TeamConfig config = test::shippedTeamConfig();
    config.roles.press_goal_side_m = press_m;
    config.roles.press_goal_side_max_x = 0.0;
    test::InProcessGame game(test::noiselessSynchOptions(5));
    for (int u = 1; u <= 6; ++u) game.addScripted("Fuzzball", u == 1);
    test::addFieldPlayer(game, config);
    const int holder = game.addScripted("Them", false);
    EXPECT_TRUE(game.addTrainer());
    game.trainer("(start)");
    for (int c = 0; c < 3; ++c) game.cycle();
    game.trainer("(change_mode play_on)");
    // Teammates 1-6 far away, out of the chase; number 7 6 m upfield of the holder, 1 m aside.
    for (int u = 1; u <= 6; ++u)
        game.trainer("(move (player Fuzzball " + std::to_string(u) + ") -40 " + std::to_string(-33 + u) + " 0)");
    game.trainer("(move (player Fuzzball 7) -26 -1 180)");
    game.trainer("(move (player Them 1) -32 0 180)");
    game.trainer("(move (ball) -32.7 0)");
    const server::World& w = game.world();
    Outcome out;
    for (int c = 0; c < 30; ++c) {
        const server::Player* me = findPlayer(w, 1, 7);
        if (!me) break;
        const core::Vec2 mine = me->body.pos - w.ball.pos;
        if (mine.x() < -0.3 && mine.norm() < 2.0) ++out.goal_side_cycles;
        if (me->state & server::kTackle) ++out.tackles;
        game.scripted(holder, "(turn 0)");  // he keeps the ball and waits
        game.cycle();
    }
    return out;
}

TEST(AgentPress, TheChaserGoesRoundAHolderToTheGoalSideAndTackles) {
    const Outcome press = pressAHolder(1.0);
    const Outcome chase = pressAHolder(0.0);
    std::printf("pressing goal-side: %d cycles goal-side, %d tackles; running at the ball: %d, %d\n",
                press.goal_side_cycles, press.tackles, chase.goal_side_cycles, chase.tackles);
    EXPECT_GE(press.goal_side_cycles, 1);
    EXPECT_GE(press.tackles, 1);
    EXPECT_EQ(chase.goal_side_cycles, 0);
}

// Two of our players near a holder 18 m from our goal, who keeps the ball (the trainer puts
// it back at his feet every cycle): the second presser takes the spot second_presser_block_m
// goal-side of the ball, on its line to our goal centre. Returns the cycles either of them
// stood within 0.7 m of that spot.
int cyclesOnTheBlockSpot(double block_m) {
    agent::TeamConfig config = test::shippedTeamConfig();
    config.roles.second_presser_block_m = block_m;
    config.roles.press_goal_side_m = 0.0;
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

TEST(AgentPress, TheSecondPresserBlocksTheShotLine) {
    const int blocking = cyclesOnTheBlockSpot(2.0);
    const int running = cyclesOnTheBlockSpot(0.0);
    std::printf("cycles on the block spot: %d with the block, %d without\n", blocking, running);
    EXPECT_GE(blocking, 3);
    EXPECT_EQ(running, 0);
}

}  // namespace
}  // namespace fuzzball
