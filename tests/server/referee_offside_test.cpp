// Referee scenarios (reference 5), offside: each checks the play modes, the referee
// messages the players hear, the score and the placement of ball and players.
#include "tests/server/referee_scenario.hpp"

namespace fuzzball::server {
namespace {

using namespace referee_test;

// TeamB's second-last player at x = 20, TeamA 3 beyond him at (30, 2), TeamA 2 at the ball
// on the centre spot, in play_on.
void placeOffsideScene(Scenario& s) {
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamB 1) 50 0 180 0 0)");
    s.trainer("(move (player TeamB 2) 20 5 180 0 0)");
    s.trainer("(move (player TeamB 3) 10 -5 180 0 0)");
    s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
    s.trainer("(move (player TeamA 3) 30 2 0 0 0)");
    s.trainer("(move (ball) 0 0)");
}

// Offside (reference 5.8): TeamA 2 plays the ball at the centre while TeamA 3 stands beyond
// TeamB's second-last player (x = 20): TeamA 3 becomes a candidate at (20, 2). When he plays
// the ball -> offside_l for 30 cycles, TeamA 3 moved behind the spot, then free_kick_r at it
// (the placement itself is checked against rcssserver by the offside_placement recording).
TEST(referee_Offside, CandidatePlaysTheBall) {
    Scenario s;
    placeOffsideScene(s);
    s.player(leftId(2), "(kick 20 0)");
    s.cycle();
    s.trainer("(move (ball) 30.5 2)");
    s.player(leftId(3), "(kick 20 0)");
    ASSERT_EQ(s.world().mode, PlayMode::OffSide_L);
    EXPECT_TRUE(s.heardMessage(rightId(2), "offside_l"));
    EXPECT_NEAR(s.world().ball.pos.x(), 20.0, 1e-9);
    EXPECT_NEAR(s.world().ball.pos.y(), 2.0, 1e-9);
    EXPECT_EQ(s.world().ball.vel.norm(), 0.0);
    // Beyond the spot: moved back by offside_kick_margin, by the referee in the step (and in
    // every step of the wait), not at the call.
    EXPECT_NEAR(s.left(3).body.pos.x(), 30.0, 1e-9);
    s.cycle();
    EXPECT_NEAR(s.left(3).body.pos.x(), 20.0 - 9.15, 1e-9);
    s.cycle(29);
    EXPECT_EQ(s.world().mode, PlayMode::OffSide_L);
    for (int u = 1; u <= 3; ++u)
        EXPECT_GE((s.left(u).body.pos - s.world().ball.pos).norm(), 9.15 + 0.3 - 1e-6) << u;
    s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::FreeKick_R);
    EXPECT_TRUE(s.heardMessage(leftId(2), "free_kick_r"));
    EXPECT_NEAR(s.world().ball.pos.x(), 20.0, 1e-9);
}

// Not offside: a player level with the ball's line when played, a candidate after an
// opponent played the ball, a kick-in, and use_offside=0. A missed kick within
// offside_active_area_size of the ball by a candidate is offside.
TEST(referee_Offside, ResetsExceptionsAndAttempts) {
    const auto setUp = placeOffsideScene;
    {   // An opponent plays the ball in between: TeamA 3 is no candidate any more.
        Scenario s;
        setUp(s);
        s.player(leftId(2), "(kick 20 0)");
        s.cycle();
        s.trainer("(move (ball) 9.5 -5)");
        s.player(rightId(3), "(kick 20 180)");
        s.cycle();
        s.trainer("(move (ball) 30.5 2)");
        s.player(leftId(3), "(kick 20 0)");
        EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    }
    {   // From a kick-in there is no offside.
        Scenario s;
        setUp(s);
        s.trainer("(change_mode kick_in_l)");
        s.player(leftId(2), "(kick 20 0)");
        EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
        s.cycle();
        s.trainer("(move (ball) 30.5 2)");
        s.player(leftId(3), "(kick 20 0)");
        EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    }
    {   // A missed kick 2 m from the ball.
        Scenario s;
        setUp(s);
        s.player(leftId(2), "(kick 20 0)");
        s.cycle();
        s.trainer("(move (ball) 32 2)");
        s.player(leftId(3), "(kick 20 0)");
        EXPECT_EQ(s.world().mode, PlayMode::OffSide_L);
    }
    {   // use_offside=0.
        SimulationOptions o = Scenario::options();
        o.sp.use_offside = false;
        Scenario s(o);
        setUp(s);
        s.player(leftId(2), "(kick 20 0)");
        s.cycle();
        s.trainer("(move (ball) 30.5 2)");
        s.player(leftId(3), "(kick 20 0)");
        EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    }
}

// A goal kick is no offside restart: TeamA 3, beyond the second-last defender when TeamA 2
// takes the goal kick, plays the ball once it is out of the area and is not offside (the
// same pass in play_on is: CandidatePlaysTheBall).
TEST(referee_Offside, NoOffsideStraightFromAGoalKick) {
    Scenario s;
    placeOffsideScene(s);
    s.trainer("(change_mode goal_kick_l)");
    s.trainer("(move (player TeamA 2) -47.6 9 0 0 0)");
    s.trainer("(move (ball) -47 9)");
    s.player(leftId(2), "(kick 100 0)");
    for (int c = 0; c < 10 && s.world().mode == PlayMode::GoalKick_L; ++c) s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::PlayOn) << "the goal kick did not leave the penalty area";
    s.cycle();
    s.trainer("(move (ball) 30.5 2)");
    s.player(leftId(3), "(kick 20 0)");
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_FALSE(s.heardMessage(rightId(2), "offside_l"));
}

// A corner kick is no offside restart either: TeamA 3 stands on the goal line's edge (x =
// 52.2), beyond the ball at the corner (x = 51.5) and the second-last defender, when TeamA 2
// takes the corner; the ball played to him there is not offside.
TEST(referee_Offside, NoOffsideStraightFromACornerKick) {
    Scenario s;
    placeOffsideScene(s);
    s.trainer("(change_mode corner_kick_l)");
    s.trainer("(move (player TeamA 3) 52.2 0 180 0 0)");
    s.trainer("(move (player TeamA 2) 51.5 33.6 -90 0 0)");
    s.trainer("(move (ball) 51.5 33)");
    s.player(leftId(2), "(kick 20 0)");
    ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
    s.cycle();
    s.trainer("(move (ball) 51.7 0)");
    s.player(leftId(3), "(kick 20 0)");
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_FALSE(s.heardMessage(rightId(2), "offside_l"));
}

}  // namespace
}  // namespace fuzzball::server
