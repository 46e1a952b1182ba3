// Referee scenarios driven in-process through the Simulation with a trainer setting up the
// situation (reference 5): each checks the play modes, the referee messages the players
// hear, the score and the placement of ball and players.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "server/simulation.hpp"
#include "tests/server/recording_outbox.hpp"
#include "server/timer/timer.hpp"

namespace fuzzball::server {
namespace {

using core::PlayMode;

using testing::Recorder;

constexpr ClientId kTrainer = 100;
// Client ids: left players 1..n, right players 11+1..
ClientId leftId(int unum) { return unum; }
ClientId rightId(int unum) { return 20 + unum; }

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
    const World& world() const { return sim_.world(); }
    const Player& left(int u) const { return sim_.world().players[u - 1]; }
    const Player& right(int u) const { return sim_.world().players[11 + u - 1]; }
    Simulation& sim() { return sim_; }

private:
    Recorder out_;
    Simulation sim_;
    SteppedTimer timer_;
};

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
    EXPECT_EQ(s.world().kick_off_side, -1);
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

// Half time and the end (reference 5.2) with 10-cycle halves: half_time, before_kick_off
// at 10; the second half is kick_off_r; with different scores time_up and time_over at 20.
TEST(referee_Time, HalfTimeSecondHalfAndTimeOver) {
    SimulationOptions o = Scenario::options();
    o.sp.half_time = 1;
    Scenario s(o);
    s.trainer("(start)");
    EXPECT_EQ(s.world().mode, PlayMode::KickOff_L);
    s.trainer("(change_mode play_on)");
    s.trainer("(move (ball) 51 0 0 2 0)");  // 1:0
    s.cycle(51);
    ASSERT_EQ(s.world().teams[0].score, 1);
    while (s.world().mode != PlayMode::BeforeKickOff && s.world().time < 20) s.cycle();
    EXPECT_EQ(s.world().time, 10);
    EXPECT_TRUE(s.heardMessage(leftId(1), "half_time"));
    EXPECT_TRUE(s.heardMessage(leftId(1), "before_kick_off"));
    EXPECT_EQ(s.world().ball.pos, core::Vec2::Zero());
    s.cycle(3);
    EXPECT_EQ(s.world().mode, PlayMode::BeforeKickOff);  // the trainer starts the half
    s.trainer("(start)");
    EXPECT_EQ(s.world().mode, PlayMode::KickOff_R);
    s.trainer("(change_mode play_on)");
    while (s.world().mode != PlayMode::TimeOver && s.world().time < 30) s.cycle();
    EXPECT_EQ(s.world().mode, PlayMode::TimeOver);
    EXPECT_EQ(s.world().time, 20);
    EXPECT_TRUE(s.heardMessage(leftId(1), "time_up"));
    EXPECT_TRUE(s.heardMessage(leftId(1), "time_over"));
    s.cycle(5);
    EXPECT_EQ(s.world().time, 20);  // nothing moves after time_over
}

// A drawn game goes to extra time (time_extended); extra halves alternate the kick-off.
TEST(referee_Time, DrawGoesToExtraTime) {
    SimulationOptions o = Scenario::options();
    o.sp.half_time = 1;
    o.sp.extra_half_time = 1;
    Scenario s(o);
    s.trainer("(start)");
    s.trainer("(change_mode play_on)");
    s.cycle(10);
    s.trainer("(start)");
    s.trainer("(change_mode play_on)");
    s.cycle(10);
    EXPECT_EQ(s.world().time, 20);
    EXPECT_TRUE(s.heardMessage(leftId(1), "time_extended"));
    EXPECT_FALSE(s.heardMessage(leftId(1), "time_up"));
    EXPECT_EQ(s.world().mode, PlayMode::BeforeKickOff);
    s.trainer("(start)");
    EXPECT_EQ(s.world().mode, PlayMode::KickOff_L);  // extra halves alternate, starting left
}

// Once normal time is over, a game with a team missing ends at once with
// time_up_without_a_team, drawn or not and extra halves or not.
TEST(referee_Time, NormalTimeOverWithATeamMissingEndsTheGame) {
    SimulationOptions o = Scenario::options();
    o.sp.half_time = 1;
    o.sp.extra_half_time = 1;
    Scenario s(o, false);
    s.trainer("(start)");
    s.trainer("(change_mode play_on)");
    s.cycle(10);
    ASSERT_TRUE(s.heardMessage(leftId(1), "half_time"));
    EXPECT_FALSE(s.heardMessage(leftId(1), "time_up_without_a_team"));  // not at half time
    s.trainer("(start)");
    s.trainer("(change_mode play_on)");
    for (int i = 0; i < 30 && s.world().mode != PlayMode::TimeOver; ++i) s.cycle();
    EXPECT_EQ(s.world().mode, PlayMode::TimeOver);
    EXPECT_EQ(s.world().time, 20);
    EXPECT_TRUE(s.heardMessage(leftId(1), "time_up_without_a_team"));
    EXPECT_FALSE(s.heardMessage(leftId(1), "time_extended"));
}

// golden_goal: the first goal of extra time ends the game at once (no after-goal kick-off);
// without it the same goal is an ordinary goal.
TEST(referee_Time, GoldenGoalEndsExtraTime) {
    for (const bool golden : {true, false}) {
        SCOPED_TRACE(golden ? "golden_goal=1" : "golden_goal=0");
        SimulationOptions o = Scenario::options();
        o.sp.half_time = 1;
        o.sp.extra_half_time = 1;
        o.sp.golden_goal = golden;
        Scenario s(o);
        s.trainer("(start)");
        s.trainer("(change_mode play_on)");
        s.cycle(10);
        s.trainer("(start)");
        s.trainer("(change_mode play_on)");
        s.cycle(10);
        ASSERT_TRUE(s.heardMessage(leftId(1), "time_extended"));
        s.trainer("(start)");
        s.trainer("(change_mode play_on)");
        s.cycle(2);
        s.trainer("(move (ball) 51 0 0 2 0)");
        s.cycle();
        EXPECT_TRUE(s.heardMessage(leftId(1), "goal_l_1"));
        EXPECT_EQ(s.world().teams[0].score, 1);
        EXPECT_EQ(s.world().time, 23);
        EXPECT_EQ(s.world().mode, golden ? PlayMode::TimeOver : PlayMode::AfterGoal_L);
    }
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
    EXPECT_EQ(s.world().kick_off_side, -1);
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

// Offside (reference 5.8): TeamA 2 plays the ball at the centre while TeamA 3 stands beyond
// TeamB's second-last player (x = 20): TeamA 3 becomes a candidate at (20, 2). When he plays
// the ball -> offside_l for 30 cycles, TeamA 3 moved behind the spot, then free_kick_r at it
// (the placement itself is checked against rcssserver by the offside_placement recording).
TEST(referee_Offside, CandidatePlaysTheBall) {
    Scenario s;
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamB 1) 50 0 180 0 0)");
    s.trainer("(move (player TeamB 2) 20 5 180 0 0)");
    s.trainer("(move (player TeamB 3) 10 -5 180 0 0)");
    s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
    s.trainer("(move (player TeamA 3) 30 2 0 0 0)");
    s.trainer("(move (ball) 0 0)");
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
    auto setUp = [](Scenario& s) {
        s.trainer("(change_mode play_on)");
        s.trainer("(move (player TeamB 1) 50 0 180 0 0)");
        s.trainer("(move (player TeamB 2) 20 5 180 0 0)");
        s.trainer("(move (player TeamB 3) 10 -5 180 0 0)");
        s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
        s.trainer("(move (player TeamA 3) 30 2 0 0 0)");
        s.trainer("(move (ball) 0 0)");
    };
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

// ---- fouls and cards (reference 5.7) ----

// Play on with TeamB 2 at (10, 0) holding the ball at (10.5, 0) and TeamA 3 behind the ball
// at (11.2, 0) facing it (body 180: p2b.x = 0.7, the foul's fail probability (0.35)^10).
void setUpFoul(Scenario& s) {
    s.trainer("(start)");
    s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
    s.player(leftId(2), "(kick 10 0)");
    ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
    s.cycle();
    s.trainer("(move (player TeamB 2) 10 0 0 0 0)");
    s.trainer("(move (player TeamA 3) 11.2 0 180 0 0)");
    s.trainer("(move (ball) 10.5 0)");
}

SimulationOptions foulOptions(double detect) {
    SimulationOptions o = Scenario::options();
    o.sp.foul_detect_probability = detect;
    return o;
}

// A seen intentional foul on a player who did not run into the tackle: the victim is
// charged, the game stops with foul_charge_l and the ball at the tackler; no card.
TEST(referee_Foul, IntentionalFoulSeenIsAFoulChargeWithoutACard) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_EQ(s.right(2).foul_cycles, 5);
    ASSERT_EQ(s.world().mode, PlayMode::FoulCharge_L);
    EXPECT_TRUE(s.heardMessage(rightId(3), "foul_charge_l"));
    EXPECT_FALSE(s.left(3).state & (kYellowCard | kRedCard));
    EXPECT_NEAR(s.world().ball.pos.x(), 11.2, 1e-9);
    EXPECT_NEAR(s.world().ball.pos.y(), 0.0, 1e-9);
    // The charged victim is frozen: his dash is ignored.
    const int dashes = s.right(2).count.dash;
    s.player(rightId(2), "(dash 100)");
    EXPECT_EQ(s.right(2).count.dash, dashes);
}

// TeamA 3 at (9, 0) facing +x, TeamB 2 between him and the ball at (10.3, 0), facing it and
// dashing: he runs into the tackle.
void setUpRunIntoTackle(Scenario& s) {
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 3) 9 0 0 0 0)");
    s.trainer("(move (player TeamB 2) 9.7 0 0 0 0)");
    s.trainer("(move (ball) 10.3 0)");
    s.player(rightId(2), "(dash 50)");
}

TEST(referee_Foul, IntentionalFoulIntoADashingPlayerGivesAYellowCard) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_TRUE(s.heardMessage(rightId(3), "foul_charge_l"));
    EXPECT_TRUE(s.heardMessage(rightId(3), "yellow_card_l_3"));
    EXPECT_TRUE(s.left(3).state & kYellowCard);
    EXPECT_TRUE(s.left(3).enabled);
    EXPECT_EQ(s.world().mode, PlayMode::FoulCharge_L);
}

TEST(referee_Foul, SecondYellowIsRedAndRemovesThePlayer) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    ASSERT_TRUE(s.heardMessage(rightId(3), "yellow_card_l_3"));
    // A successful intentional foul does not freeze the tackler.
    EXPECT_EQ(s.left(3).tackle_cycles, 0);
    // The charged victim cannot dash for foul_cycles (5) cycles: then the same again.
    s.cycle(6);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_TRUE(s.heardMessage(rightId(3), "red_card_l_3"));
    EXPECT_TRUE(s.left(3).state & kRedCard);
    EXPECT_FALSE(s.left(3).state & kYellowCard);
    EXPECT_FALSE(s.left(3).enabled);
    EXPECT_LT((s.left(3).body.pos - parkingSpot(1, 3)).norm(), 1e-9);
}

// Only a successful tackle is judged: one that cannot reach the ball charges nobody.
TEST(referee_Foul, FailedTackleIsNotJudged) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    s.trainer("(move (player TeamA 3) 13 0 180 0 0)");  // 2.5 m from the ball: beyond tackle_dist
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_EQ(s.right(2).foul_cycles, 0);
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
}

TEST(referee_Foul, UndetectedFoulStillChargesTheVictim) {
    Scenario s(foulOptions(0.0));
    setUpFoul(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_EQ(s.right(2).foul_cycles, 5);
    EXPECT_FALSE(s.left(3).state & (kYellowCard | kRedCard));
    for (const auto& h : s.heard(rightId(3))) EXPECT_EQ(h.find("card"), std::string::npos) << h;
    s.cycle();
    EXPECT_EQ(s.right(2).foul_cycles, 4);
}

// Without "on" nobody is charged; with an opponent dashing into the tackle from in front the
// referee sees an unintentional foul with the tackler's foul_detect_probability (0.5):
// foul_charge_l with the ball at the tackler, then a free kick for TeamB. Over 200 seeds the
// share of successful tackles called must be 0.5 within four standard deviations (a rule that
// always or never calls, or calls with 0.25 or 0.75, fails).
TEST(referee_Foul, UnintentionalFoulGivesFoulChargeThenFreeKick) {
    int called = 0, tackled = 0;
    for (unsigned seed = 1; seed <= 200; ++seed) {
        SimulationOptions o = Scenario::options();
        o.seed = seed;
        Scenario s(o);
        s.trainer("(start)");
        s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
        s.player(leftId(2), "(kick 10 0)");
        ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
        s.cycle();
        // TeamA 3 at (9, 0) facing +x, TeamB 2 between him and the ball, facing it, dashing.
        s.trainer("(move (player TeamA 3) 9 0 0 0 0)");
        s.trainer("(move (player TeamB 2) 9.7 0 0 0 0)");
        s.trainer("(move (ball) 10.3 0)");
        s.player(rightId(2), "(dash 50)");
        s.player(leftId(3), "(tackle 0)");
        EXPECT_EQ(s.right(2).foul_cycles, 0);
        if (!(s.left(3).state & kTackle)) {  // a failed tackle is not judged
            EXPECT_EQ(s.world().mode, PlayMode::PlayOn) << "seed " << seed;
            continue;
        }
        ++tackled;
        if (s.world().mode == PlayMode::PlayOn) continue;
        ++called;
        ASSERT_EQ(s.world().mode, PlayMode::FoulCharge_L) << "seed " << seed;
        EXPECT_TRUE(s.heardMessage(rightId(3), "foul_charge_l"));
        EXPECT_NEAR(s.world().ball.pos.x(), 9.0, 1e-9);
        s.cycle(30);
        EXPECT_EQ(s.world().mode, PlayMode::FoulCharge_L);
        s.cycle();
        EXPECT_EQ(s.world().mode, PlayMode::FreeKick_R);
        EXPECT_TRUE(s.heardMessage(leftId(2), "free_kick_r"));
    }
    std::printf("unintentional foul: %d of %d successful tackles called\n", called, tackled);
    ASSERT_GE(tackled, 150);  // the tackle from 1.3 m succeeds most of the time
    const double sigma = std::sqrt(tackled * 0.5 * 0.5);
    EXPECT_NEAR(called, tackled * 0.5, 4.0 * sigma);
}

}  // namespace
}  // namespace fuzzball::server
