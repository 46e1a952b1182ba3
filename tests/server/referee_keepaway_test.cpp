// Keepaway (rcssserver's KeepawayRef; recording keepaway checks it against rcssserver with
// rcssserver's reset spots given): the spots fuzzball-server draws itself, the kick-off, the
// two ends of an episode, worked out by hand for a 20 x 20 area.
#include "tests/server/referee_scenario.hpp"

namespace fuzzball::server {
namespace {

using namespace referee_test;

SimulationOptions keepaway() {
    SimulationOptions o = Scenario::options();
    o.sp.keepaway = true;
    o.sp.keepaway_length = 20;
    o.sp.keepaway_width = 20;
    o.sp.use_offside = false;
    return o;
}

// Which corner box (0 bottom-left, 1 bottom-right, 2 top-right: 3 m inside the area's
// corners) a spot is in, -1 for none.
int cornerBox(const core::Vec2& p) {
    const bool left = p.x() >= -10 && p.x() <= -7, right = p.x() >= 7 && p.x() <= 10;
    const bool bottom = p.y() >= -10 && p.y() <= -7, top = p.y() >= 7 && p.y() <= 10;
    if (left && bottom) return 0;
    if (right && bottom) return 1;
    if (right && top) return 2;
    return -1;
}

int resets(Scenario& s) {
    int n = 0;
    for (const auto& h : s.heard(leftId(2)))
        if (h.substr(h.find(' ') + 1) == "training Keepaway 1") ++n;
    return n;
}

// The trainer's (start) goes straight to play_on, which resets the field: the three keepers
// in the three corner boxes in turn, the takers near (-10, 10), the ball at (-6, -6), at rest.
TEST(referee_Keepaway, KickOffGoesToPlayOnAndResetsTheField) {
    Scenario s(keepaway());
    s.player(leftId(2), "(dash 100)");
    s.cycle();
    s.trainer("(start)");
    ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_EQ(s.world().ball.pos, core::Vec2(-6.0, -6.0));
    const int first = cornerBox(s.left(1).body.pos);
    ASSERT_GE(first, 0);
    for (int u = 1; u <= 3; ++u) {
        EXPECT_EQ(cornerBox(s.left(u).body.pos), (first + u - 1) % 3) << u;
        EXPECT_EQ(s.left(u).body.vel, core::Vec2::Zero()) << u;
        EXPECT_EQ(s.left(u).body.stamina, s.world().sp.stamina_max) << u;  // recovered
        const core::Vec2 t = s.right(u).body.pos;
        EXPECT_TRUE(t.x() >= -10 && t.x() <= -7 && t.y() >= 7 && t.y() <= 10) << u;
    }
    EXPECT_EQ(resets(s), 0);  // the first reset is not announced
}

// The ball out of the area: at the next analysis the referee says so and resets the field.
TEST(referee_Keepaway, BallOutOfTheAreaEndsTheEpisode) {
    Scenario s(keepaway());
    s.trainer("(start)");
    s.trainer("(move (ball) 10.5 0)");
    s.cycle();
    EXPECT_EQ(resets(s), 1);
    EXPECT_EQ(s.world().ball.pos, core::Vec2(-6.0, -6.0));
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
}

// A taker at the ball (with a keeper there too) for 4 analyses: the fifth resets the field.
// A keeper alone at the ball sets the takers' time back to 0.
TEST(referee_Keepaway, TakersTimeEndsTheEpisode) {
    Scenario s(keepaway());
    s.trainer("(start)");
    s.trainer("(move (player TeamB 2) -6 -6.7 90 0 0)");
    s.trainer("(move (player TeamA 2) -6 -5.3 -90 0 0)");
    s.cycle(3);
    s.trainer("(move (player TeamB 2) 0 0 90 0 0)");  // l2 alone: back to 0
    s.cycle();
    s.trainer("(move (player TeamB 2) -6 -6.7 90 0 0)");
    s.cycle(4);
    EXPECT_EQ(resets(s), 0);
    s.cycle();
    EXPECT_EQ(resets(s), 1);
}

// No foul is judged in keepaway: r2's intentional tackle of l2, who has the ball, with every
// foul seen.
TEST(referee_Keepaway, NoFouls) {
    SimulationOptions o = keepaway();
    o.sp.foul_detect_probability = 1;
    Scenario s(o);
    s.trainer("(start)");
    s.trainer("(move (player TeamA 2) -6 -5.4 -90 0 0)");
    s.trainer("(move (player TeamB 2) -6 -6.7 90 0 0)");
    s.player(rightId(2), "(tackle 0 on)");
    s.cycle();
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
    EXPECT_EQ(s.left(2).foul_cycles, 0);
}

}  // namespace
}  // namespace fuzzball::server
