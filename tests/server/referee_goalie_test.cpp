// Referee scenarios (reference 5), the goalie: catch faults, the catch ban, back passes, and free-kick faults: each checks the play modes, the referee
// messages the players hear, the score and the placement of ball and players.
#include "tests/server/referee_scenario.hpp"

namespace fuzzball::server {
namespace {

using namespace referee_test;

// The ball held by the goalie: player_size + ball_size in front of him, at rest.
void expectBallHeldBy(const Player& g, const World& w) {
    const core::Vec2 want = g.body.pos + core::polar(0.3 + 0.085, g.body.body);
    EXPECT_NEAR((w.ball.pos - want).norm(), 0.0, 1e-6) << w.ball.pos.transpose();
    EXPECT_EQ(w.ball.vel.norm(), 0.0);
}

// The goalie catches a shot in his area: goalie_catch_ball_l, free_kick_l, the ball follows
// him when he moves (goalie_max_moves) and turns; a catch outside the area is a catch fault
// -> free_kick_r after 30 cycles.
TEST(referee_Catch, FreeKickThenCatchFault) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 1) -48 0 0 0 0)");
    s.trainer("(move (player TeamB 2) -40 0 180 0 0)");
    s.trainer("(move (ball) -47.2 0)");
    s.player(rightId(2), "(dash 0)");
    s.player(leftId(1), "(catch 0)");
    EXPECT_EQ(s.world().mode, PlayMode::FreeKick_L);
    EXPECT_TRUE(s.heardMessage(rightId(2), "goalie_catch_ball_l"));
    EXPECT_TRUE(s.heardMessage(rightId(2), "free_kick_l"));
    s.cycle(3);
    expectBallHeldBy(s.left(1), s.world());
    // He moves with the ball to (-45, 10), then turns: the ball stays in front of him.
    s.player(leftId(1), "(move -45 10)");
    s.cycle();
    EXPECT_NEAR((s.left(1).body.pos - core::Vec2(-45.0, 10.0)).norm(), 0.0, 1e-9);
    expectBallHeldBy(s.left(1), s.world());
    const double body_before = s.left(1).body.body;
    s.player(leftId(1), "(turn 90)");
    s.cycle();
    EXPECT_GT(std::abs(core::normalizeAngle(s.left(1).body.body - body_before)), core::deg2rad(30.0));
    expectBallHeldBy(s.left(1), s.world());
    EXPECT_GT(s.world().ball.pos.y(), 10.0 + 0.2);  // turned toward +y: the ball went with him
    EXPECT_EQ(s.world().mode, PlayMode::FreeKick_L);
    // Outside the area.
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 1) -30 0 0 0 0)");
    s.trainer("(move (ball) -29.2 0)");
    s.cycle(6);  // the catch ban is over
    s.player(leftId(1), "(catch 0)");
    EXPECT_EQ(s.world().mode, PlayMode::CatchFault_L);
    EXPECT_TRUE(s.heardMessage(rightId(2), "catch_fault_l"));
    const int t = s.world().time;
    for (int i = 0; i < 40 && s.world().mode == PlayMode::CatchFault_L; ++i) s.cycle();
    EXPECT_EQ(s.world().mode, PlayMode::FreeKick_R);
    EXPECT_EQ(s.world().time, t + 1);  // the clock stood still during the fault
}

// Every accepted catch starts a ban of catch_ban_cycle (5) cycles: a catch within it is
// refused (the ball in reach stays loose), one after it succeeds.
TEST(referee_Catch, CatchBanRefusesACatchForFiveCycles) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 1) -48 0 0 0 0)");
    s.trainer("(move (ball) -40 0)");
    s.player(leftId(1), "(catch 0)");  // accepted, but the ball is 8 m away: missed
    EXPECT_TRUE(s.left(1).state & kCatchFault);
    EXPECT_EQ(s.left(1).catch_ban, 5);
    int refused = 0;
    for (int c = 1; c <= 10; ++c) {
        s.cycle();
        if (s.left(1).catch_ban == 0) break;  // the ban is over: the next attempt counts
        s.trainer("(move (ball) -47.2 0)");  // at rest in the middle of the catchable area
        s.player(leftId(1), "(catch 0)");
        ASSERT_EQ(s.world().mode, PlayMode::PlayOn) << "caught " << c << " cycles after the first attempt";
        EXPECT_EQ(s.world().ball_holder, -1) << c;
        ++refused;
    }
    EXPECT_EQ(refused, 4);  // cycles 1..4 of the ban
    ASSERT_EQ(s.left(1).catch_ban, 0);
    s.cycle();
    s.trainer("(move (ball) -47.2 0)");
    s.player(leftId(1), "(catch 0)");
    EXPECT_EQ(s.world().mode, PlayMode::FreeKick_L);
    EXPECT_TRUE(s.heardMessage(rightId(2), "goalie_catch_ball_l"));
}

// Free-kick fault (reference 5.4; verified on rcssserver 19): the kick-off taker kicks, dashes
// and kicks again before anyone else touched the ball -> free_kick_fault_l, the clock stands
// for 30 cycles, then free_kick_r with the ball where the fault happened.
TEST(referee_FreeKickFault, TakerKicksAgainAfterADash) {
    Scenario s;
    s.trainer("(start)");
    ASSERT_EQ(s.world().mode, PlayMode::KickOff_L);
    s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
    s.player(leftId(2), "(kick 10 0)");
    ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
    s.cycle();
    s.player(leftId(2), "(dash 50)");
    s.cycle();
    ASSERT_LE((s.world().ball.pos - s.left(2).body.pos).norm(), 0.7 + 0.3 + 0.085);
    s.player(leftId(2), "(kick 10 0)");
    ASSERT_EQ(s.world().mode, PlayMode::FreeKickFault_L);
    EXPECT_TRUE(s.heardMessage(rightId(2), "free_kick_fault_l"));
    EXPECT_EQ(s.world().ball.vel.norm(), 0.0);
    const core::Vec2 spot = s.world().ball.pos;
    const int t = s.world().time;
    s.cycle(30);
    EXPECT_EQ(s.world().mode, PlayMode::FreeKickFault_L);
    EXPECT_EQ(s.world().time, t);
    // In the last 5 cycles of the wait TeamA was cleared from the ball.
    for (int u = 1; u <= 3; ++u) EXPECT_GE((s.left(u).body.pos - spot).norm(), 9.15 + 0.3 - 1e-6) << u;
    s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::FreeKick_R);
    EXPECT_TRUE(s.heardMessage(leftId(2), "free_kick_r"));
    EXPECT_LT((s.world().ball.pos - spot).norm(), 1e-9);
    EXPECT_EQ(s.world().kick_off_side, Side::Right);
}

// A re-kick without a dash in between is a compound kick; once another player touched the
// ball the taker may dash and kick again. With free_kick_faults=0 nothing is called.
TEST(referee_FreeKickFault, CompoundKickAndOtherTouchAreAllowed) {
    Scenario s;
    s.trainer("(start)");
    s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
    s.player(leftId(2), "(kick 10 0)");
    s.cycle();
    s.player(leftId(2), "(kick 10 0)");  // no dash since the kick-off: allowed
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    s.cycle();
    // A teammate plays the ball, then the taker dashes and kicks: allowed.
    const core::Vec2 b = s.world().ball.pos;
    s.trainer("(move (player TeamA 3) " + std::to_string(b.x() - 0.5) + " 0.6 0 0 0)");
    s.player(leftId(3), "(kick 10 0)");
    s.cycle();
    s.player(leftId(2), "(dash 50)");
    s.cycle();
    s.trainer("(move (player TeamA 2) " + std::to_string(s.world().ball.pos.x() - 0.5) + " 0 0 0 0)");
    s.player(leftId(2), "(kick 10 0)");
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_FALSE(s.heardMessage(rightId(2), "free_kick_fault_l"));

    SimulationOptions o = Scenario::options();
    o.sp.free_kick_faults = false;
    Scenario off(o);
    off.trainer("(start)");
    off.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
    off.player(leftId(2), "(kick 10 0)");
    off.cycle();
    off.player(leftId(2), "(dash 50)");
    off.cycle();
    off.player(leftId(2), "(kick 10 0)");
    EXPECT_EQ(off.world().mode, PlayMode::PlayOn);
}

// A punched (failed) catch of a teammate's pass is a back pass too (reference 5.6):
// back_pass_l, 30 cycles, then indirect_free_kick_r with the ball out of the goal area.
TEST(referee_BackPass, PunchedCatch) {
    SimulationOptions o = Scenario::options();
    o.sp.catch_probability = 0.0;  // every catch in reach fails
    Scenario s(o);
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 1) -51 0 0 0 0)");
    s.trainer("(move (player TeamA 2) -40 0 180 0 0)");
    s.trainer("(move (ball) -40.6 0)");
    s.player(leftId(2), "(kick 10 0)");
    s.cycle();
    s.trainer("(move (ball) -50.2 0)");
    s.player(leftId(1), "(catch 0)");
    ASSERT_EQ(s.world().mode, PlayMode::BackPass_L);
    EXPECT_FALSE(s.heardMessage(rightId(2), "goalie_catch_ball_l"));
    EXPECT_TRUE(s.heardMessage(rightId(2), "back_pass_l"));
    EXPECT_EQ(s.world().ball_holder, -1);
    for (int i = 0; i < 40 && s.world().mode == PlayMode::BackPass_L; ++i) s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::IndFreeKick_R);
    EXPECT_TRUE(s.heardMessage(rightId(2), "indirect_free_kick_r"));
    EXPECT_NEAR(s.world().ball.pos.x(), -(52.5 - 5.5), 1e-9);
}

}  // namespace
}  // namespace fuzzball::server
