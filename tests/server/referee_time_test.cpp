// Referee scenarios (reference 5), halves, extra time and the end of the game: each checks the play modes, the referee
// messages the players hear, the score and the placement of ball and players.
#include "tests/server/referee_scenario.hpp"

namespace fuzzball::server {
namespace {

using namespace referee_test;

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

// The wind (rcssserver's Weather): wind_force 40 at wind_dir 60 is (20, 34.64); every half
// time turns it round (half time at 10, the first extra half at 20 turns it back).
TEST(referee_Time, WindTurnsRoundAtEveryHalfTime) {
    SimulationOptions o = Scenario::options();
    o.sp.half_time = 1;
    o.sp.extra_half_time = 1;
    o.sp.wind_force = 40;
    o.sp.wind_dir = 60;
    o.sp.wind_rand = 1e-9;
    Scenario s(o);
    const core::Vec2 wind(20.0, 40.0 * std::sqrt(3.0) / 2.0);
    EXPECT_NEAR((s.world().wind.vector - wind).norm(), 0.0, 1e-12);
    EXPECT_EQ(s.world().wind.rand, 1e-9);
    s.trainer("(start)");
    s.trainer("(change_mode play_on)");
    s.cycle(10);
    ASSERT_EQ(s.world().mode, PlayMode::BeforeKickOff);
    EXPECT_NEAR((s.world().wind.vector + wind).norm(), 0.0, 1e-12);
    s.trainer("(start)");
    s.trainer("(change_mode play_on)");
    s.cycle(10);
    ASSERT_TRUE(s.heardMessage(leftId(1), "time_extended"));
    EXPECT_NEAR((s.world().wind.vector - wind).norm(), 0.0, 1e-12);
}

// wind_random: drawn once for the match from the game's seed (force in [0, 100], rand in
// [0, 0.5]); the same seed gives the same wind; wind_none wins over it.
TEST(referee_Time, RandomWindIsDrawnOncePerMatchFromTheSeed) {
    auto windOf = [](unsigned seed, bool none) {
        SimulationOptions o = Scenario::options();
        o.seed = seed;
        o.sp.wind_random = true;
        o.sp.wind_none = none;
        Scenario s(o);
        const physics::Wind first = s.world().wind;
        s.trainer("(change_mode play_on)");
        s.cycle(5);
        EXPECT_EQ(s.world().wind.vector, first.vector);  // not drawn again
        return first;
    };
    const physics::Wind a = windOf(9, false), b = windOf(9, false), c = windOf(10, false);
    EXPECT_EQ(a.vector, b.vector);
    EXPECT_EQ(a.rand, b.rand);
    EXPECT_NE(a.vector, c.vector);
    for (const physics::Wind& w : {a, c}) {
        EXPECT_LE(w.vector.norm(), 100.0);
        EXPECT_GE(w.rand, 0.0);
        EXPECT_LE(w.rand, 0.5);
        EXPECT_GT(w.rand, 0.0);
    }
    const physics::Wind none = windOf(9, true);
    EXPECT_EQ(none.vector, core::Vec2::Zero());
    EXPECT_EQ(none.rand, 0.0);
}

}  // namespace
}  // namespace fuzzball::server
