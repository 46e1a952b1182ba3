// Referee scenarios (reference 5), kick-ins, goal and corner kicks, goals and kick-offs, drop balls, indirect free kicks: each checks the play modes, the referee
// messages the players hear, the score and the placement of ball and players.
#include "tests/server/referee_scenario.hpp"

namespace fuzzball::server {
namespace {

using namespace referee_test;

// The ball kicked over a touch line by TeamA: kick_in_r on the line where the ball is, TeamA
// kept 9.15 m away.
TEST(referee_KickIn, AfterTheBallCrossesATouchLine) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 2) 10 32 90 0 0)");
    s.trainer("(move (player TeamA 3) 12 30 0 0 0)");
    s.trainer("(move (ball) 10 32.7)");
    s.player(leftId(2), "(kick 100 0)");  // body 90: straight toward +y
    for (int i = 0; i < 5 && s.world().mode == PlayMode::PlayOn; ++i) s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::KickIn_R);
    EXPECT_TRUE(s.heardMessage(leftId(2), "kick_in_r"));
    EXPECT_TRUE(s.heardMessage(rightId(2), "kick_in_r"));
    EXPECT_DOUBLE_EQ(s.world().ball.pos.y(), 34.0);
    EXPECT_NEAR(s.world().ball.pos.x(), 10.0, 1e-6);
    EXPECT_EQ(s.world().ball.vel.norm(), 0.0);
    for (int u : {2, 3}) EXPECT_GE((s.left(u).body.pos - s.world().ball.pos).norm(), 9.15 + 0.3) << u;
    EXPECT_EQ(s.world().kick_off_side, Side::Right);
}

// Nobody touched the ball since the mode changed: over the touch line -> drop ball on the line.
TEST(referee_KickIn, UntouchedBallOverTheTouchLineIsDropped) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (ball) -20 -33 0 0 -2)");
    s.cycle(3);
    EXPECT_TRUE(s.heardMessage(leftId(2), "drop_ball"));
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_DOUBLE_EQ(s.world().ball.pos.y(), -34.0);
}

// Over the right goal line outside the posts: last touched by the attackers (TeamA) -> goal
// kick for TeamB at (47, +-9.16); then play_on once the ball has left the penalty area.
TEST(referee_GoalKick, AttackersLastAndPlayOnWhenTheBallLeavesThePenaltyArea) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 2) 51 20 0 0 0)");
    s.trainer("(move (player TeamA 3) 45 5 0 0 0)");
    s.trainer("(move (ball) 51.6 20)");
    s.player(leftId(2), "(kick 100 0)");
    for (int i = 0; i < 5 && s.world().mode == PlayMode::PlayOn; ++i) s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::GoalKick_R);
    EXPECT_TRUE(s.heardMessage(rightId(1), "goal_kick_r"));
    EXPECT_DOUBLE_EQ(s.world().ball.pos.x(), 52.5 - 5.5);
    EXPECT_DOUBLE_EQ(s.world().ball.pos.y(), 9.16);
    s.cycle();
    // TeamA (the opponents) out of TeamB's penalty area (36..52.5 x +-20.16, plus size).
    const auto& p3 = s.left(3).body.pos;
    EXPECT_FALSE(p3.x() > 36.0 - 0.3 && std::abs(p3.y()) < 20.16 + 0.3) << p3.transpose();
    // The goal kick is taken: out of the area -> play_on.
    s.trainer("(move (ball) 40 0 0 -3 0)");
    for (int i = 0; i < 5 && s.world().mode == PlayMode::GoalKick_R; ++i) s.cycle();
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_TRUE(s.heardMessage(rightId(1), "play_on"));
}

// Over TeamB's goal line last touched by TeamB -> corner kick for TeamA at (51.5, 33).
TEST(referee_CornerKick, DefendersLast) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamB 2) 51 25 0 0 0)");
    s.trainer("(move (ball) 51.6 25)");
    s.player(rightId(2), "(kick 100 0)");  // body 0 (global +x after the trainer move)
    for (int i = 0; i < 5 && s.world().mode == PlayMode::PlayOn; ++i) s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::CornerKick_L);
    EXPECT_TRUE(s.heardMessage(leftId(2), "corner_kick_l"));
    EXPECT_DOUBLE_EQ(s.world().ball.pos.x(), 52.5 - 1.0);
    EXPECT_DOUBLE_EQ(s.world().ball.pos.y(), 34.0 - 1.0);
    EXPECT_GE((s.right(2).body.pos - s.world().ball.pos).norm(), 9.15 + 0.3);
}

// A goal: goal_l_1 (no goal_l announcement), score 1:0, the clock stopped for 50 cycles, then
// kick_off_r with the ball at the centre and every player in his own half.
TEST(referee_Goal, ThenTheConcedingTeamKicksOff) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 2) 30 0 0 0 0)");   // in the opponent half
    s.trainer("(move (player TeamB 2) -20 5 0 0 0)");  // in the opponent half
    s.trainer("(move (ball) 51 0 0 2 0)");
    s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::AfterGoal_L);
    const int goal_time = s.world().time;
    EXPECT_TRUE(s.heardMessage(leftId(2), "goal_l_1"));
    EXPECT_FALSE(s.heardMessage(leftId(2), "goal_l"));
    EXPECT_EQ(s.world().teams[0].score, 1);
    EXPECT_EQ(s.world().teams[1].score, 0);
    s.cycle(50);
    EXPECT_EQ(s.world().mode, PlayMode::AfterGoal_L);
    EXPECT_EQ(s.world().time, goal_time);
    s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::KickOff_R);
    EXPECT_TRUE(s.heardMessage(rightId(3), "kick_off_r"));
    EXPECT_EQ(s.world().ball.pos, core::Vec2::Zero());
    for (int u = 1; u <= 3; ++u) {
        EXPECT_LE(s.left(u).body.pos.x(), 0.0) << u;
        EXPECT_GE(s.right(u).body.pos.x(), 0.0) << u;
        // TeamA does not kick off: out of the centre circle.
        EXPECT_GE(s.left(u).body.pos.norm(), 9.15 + 0.3 - 1e-9) << u;
    }
    // The kick-off is taken: play_on.
    s.trainer("(move (player TeamB 2) 0.5 0 180 0 0)");
    s.player(rightId(2), "(kick 50 0)");
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
}

// auto_mode: with fewer than 22 players the kick-off comes after connect_wait cycles.
TEST(referee_AutoMode, KickOffAfterConnectWait) {
    SimulationOptions o = Scenario::options();
    o.sp.auto_mode = true;
    o.sp.connect_wait = 7;
    o.sp.kick_off_wait = 3;
    Scenario s(o);
    s.cycle(6);
    EXPECT_EQ(s.world().mode, PlayMode::BeforeKickOff);
    s.cycle();
    EXPECT_EQ(s.world().mode, PlayMode::KickOff_L);
    EXPECT_TRUE(s.heardMessage(leftId(2), "kick_off_l"));
}

// forbid_kick_off_offside: a player waiting in the opponent half before the kick-off is sent
// back into his own half.
TEST(referee_KickOff, NobodyWaitsInTheOpponentHalf) {
    Scenario s;
    s.trainer("(move (player TeamA 2) 10 3 0 0 0)");
    s.trainer("(move (player TeamB 3) -20 -3 0 0 0)");
    s.cycle();
    EXPECT_LE(s.left(2).body.pos.x(), 0.0);
    EXPECT_GE(s.right(3).body.pos.x(), 0.0);
    s.trainer("(start)");
    s.trainer("(move (player TeamA 3) 5 -2 0 0 0)");
    s.cycle();
    EXPECT_DOUBLE_EQ(s.left(3).body.pos.x(), -0.3);  // during the kick-off: to x = -size
}

// A ball stuck in a penalty area is dropped at the corner of the area.
TEST(referee_DropBall, OutOfThePenaltyArea) {
    SimulationOptions o = Scenario::options();
    o.sp.drop_ball_time = 5;
    Scenario s(o);
    s.trainer("(change_mode play_on)");
    s.trainer("(move (ball) 45 -3)");
    s.cycle(6);  // the first cycle sets the stuck rule's reference point
    EXPECT_TRUE(s.heardMessage(leftId(1), "drop_ball"));
    EXPECT_NEAR(s.world().ball.pos.x(), 36.0, 1e-6);
    EXPECT_NEAR(s.world().ball.pos.y(), -20.16, 1e-6);
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
}

// A goal straight from an indirect free kick does not count (reference 5.5): TeamA's kick
// into TeamB's goal is a goal kick for TeamB. A direct free kick from the same spot is a goal,
// and so is the indirect one once another player touched the ball on its way.
TEST(referee_IndirectFreeKick, NoGoalStraightFromIt) {
    enum class Kick { Direct, Indirect, IndirectTouched };
    for (const Kick k : {Kick::Direct, Kick::Indirect, Kick::IndirectTouched}) {
        SCOPED_TRACE(static_cast<int>(k));
        Scenario s;
        s.trainer("(move (player TeamB 1) 50 30 0 0 0)");  // their goalie out of the way
        // Far from the ball's way, but deep enough that TeamA 3 is not offside.
        s.trainer("(move (player TeamB 2) 49 30 0 0 0)");
        s.trainer("(move (player TeamB 3) 49 -30 0 0 0)");
        s.trainer("(move (player TeamA 2) 39.4 0 0 0 0)");
        s.trainer("(move (player TeamA 3) 47 -3 0 0 0)");
        s.trainer(k == Kick::Direct ? "(change_mode free_kick_l)" : "(change_mode indirect_free_kick_l)");
        s.trainer("(move (ball) 40 0)");
        s.player(leftId(2), "(kick 100 0)");
        ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
        if (k == Kick::IndirectTouched) {
            s.cycle();
            // TeamA 3 plays it on toward the goal.
            const core::Vec2 b = s.world().ball.pos;
            s.trainer("(move (player TeamA 3) " + std::to_string(b.x() - 0.5) + " " +
                      std::to_string(b.y()) + " 0 0 0)");
            s.player(leftId(3), "(kick 100 0)");
        }
        for (int i = 0; i < 20 && s.world().mode == PlayMode::PlayOn; ++i) s.cycle();
        if (k == Kick::Indirect) {
            EXPECT_EQ(s.world().mode, PlayMode::GoalKick_R);
            EXPECT_EQ(s.world().teams[0].score, 0);
            EXPECT_FALSE(s.heardMessage(leftId(2), "goal_l_1"));
        } else {
            EXPECT_EQ(s.world().mode, PlayMode::AfterGoal_L);
            EXPECT_EQ(s.world().teams[0].score, 1);
            EXPECT_TRUE(s.heardMessage(leftId(2), "goal_l_1"));
        }
    }
}

// A set play not taken within drop_ball_time cycles: drop_ball, then play_on at once.
TEST(referee_DropBall, SetPlayNotTakenInTime) {
    SimulationOptions o = Scenario::options();
    o.sp.drop_ball_time = 8;
    Scenario s(o);
    s.trainer("(move (ball) 10 10)");
    s.trainer("(change_mode free_kick_l)");
    s.cycle(7);
    EXPECT_EQ(s.world().mode, PlayMode::FreeKick_L);
    EXPECT_FALSE(s.heardMessage(leftId(2), "drop_ball"));
    s.cycle();
    EXPECT_TRUE(s.heardMessage(leftId(2), "drop_ball"));
    EXPECT_TRUE(s.heardMessage(rightId(2), "play_on"));
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_NEAR((s.world().ball.pos - core::Vec2(10.0, 10.0)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace fuzzball::server
