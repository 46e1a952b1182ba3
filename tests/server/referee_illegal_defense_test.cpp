// Illegal defense (rcssserver's IllegalDefenseRef; recording illegal_defense checks it against
// rcssserver): the counts, the call, its wait and the free kick, worked out by hand.
#include "tests/server/referee_scenario.hpp"

namespace fuzzball::server {
namespace {

using namespace referee_test;

SimulationOptions illegalDefense(int number, int duration) {
    SimulationOptions o = Scenario::options();
    o.sp.illegal_defense_number = number;
    o.sp.illegal_defense_duration = duration;
    return o;
}

// The goalie l1 and l2 in the left zone (x < -36, |y| < 20.16), l3 outside below the ball
// (facing it); r2 kicks the ball softly along -x (it stays in the left half).
void setUp(Scenario& s, bool r2_kicks = true) {
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 1) -50 0 0 0 0)");
    s.trainer("(move (player TeamA 2) -45 5 0 0 0)");
    s.trainer("(move (player TeamA 3) -25.5 -0.8 90 0 0)");
    s.trainer("(move (player TeamB 2) -25 0 180 0 0)");
    s.trainer("(move (ball) -25.5 0)");
    if (r2_kicks) s.player(rightId(2), "(kick 10 0)");
}

// Two in the zone, illegal_defense_number 2, duration 5: the fifth analysis after r2's kick
// calls it; the ball to (-41.5, 0), the clock stops, free_kick_r after the 30-cycle wait.
TEST(referee_IllegalDefense, EnoughDefendersForTheDurationAreCalled) {
    Scenario s(illegalDefense(2, 5));
    setUp(s);
    s.cycle(4);
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    s.cycle();
    ASSERT_EQ(s.world().mode, PlayMode::IllegalDefense_L);
    EXPECT_TRUE(s.heardMessage(rightId(1), "illegal_defense_l"));
    EXPECT_EQ(s.world().ball.pos, core::Vec2(-41.5, 0.0));
    EXPECT_EQ(s.world().ball.vel, core::Vec2::Zero());
    EXPECT_EQ(s.world().kick_off_side, Side::Right);
    const int time = s.world().time;
    s.cycle(30);
    EXPECT_EQ(s.world().mode, PlayMode::IllegalDefense_L);
    EXPECT_EQ(s.world().time, time);
    // the last five cycles cleared the left players to 5.5 m of the ball
    EXPECT_GE((s.left(2).body.pos - s.world().ball.pos).norm(), 5.5 - 1e-9);
    s.cycle();
    EXPECT_EQ(s.world().mode, PlayMode::FreeKick_R);
}

// illegal_defense_number 3 with two in the zone, and the rule off (number 0, the default):
// no call however long they stay.
TEST(referee_IllegalDefense, FewerDefendersOrTheRuleOffAreNotCalled) {
    for (int number : {3, 0}) {
        Scenario s(illegalDefense(number, 5));
        setUp(s);
        s.cycle(40);
        EXPECT_EQ(s.world().mode, PlayMode::PlayOn) << number;
        EXPECT_FALSE(s.heardMessage(rightId(1), "illegal_defense_l")) << number;
    }
}

// The defending team kicked last (l3's kick two cycles after r2's): no count from then on. Kicks of both teams in one cycle:
// nobody kicked last, no count, whichever came last.
TEST(referee_IllegalDefense, OnlyAfterTheOtherTeamsKick) {
    {
        Scenario s(illegalDefense(2, 5));
        setUp(s);
        s.cycle(2);  // two analyses counted
        s.player(leftId(3), "(kick 10 0)");  // the ball still kickable for him, 0.94 m away
        s.cycle(20);
        EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    }
    {
        Scenario s(illegalDefense(2, 5));
        setUp(s, false);
        // l3's kick first: the last team to kick would be the right one
        s.player(leftId(3), "(kick 10 0)");
        s.player(rightId(2), "(kick 10 0)");
        s.cycle(20);
        EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    }
}

}  // namespace
}  // namespace fuzzball::server
