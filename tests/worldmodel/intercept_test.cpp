// Intercept cycles on cases computed by hand from the dash model (reference 3.3, 4.2).
#include <gtest/gtest.h>

#include "worldmodel/intercept.hpp"

namespace fuzzball::wm {
namespace {

TEST(worldmodel_Intercept, BallAtRestStraightAhead) {
    core::ServerParams sp;
    const core::PlayerType t = core::defaultPlayerType(sp);
    // Full dashes from rest, type 0: accel 0.6, decay 0.4, cap 1.05. Distances run:
    // 0.6, 1.44, 2.376, 3.350, 4.340, 5.336, 6.334, 7.334, 8.333, 9.333 ...
    EXPECT_NEAR(dashDistance(t, sp, 1.0, 0.0, 3), 2.376, 1e-9);
    InterceptQuery q;
    q.body_rad = 0.0;
    q.control_radius = t.kickableArea(sp);
    // Gap 10 - 1.085 = 8.915 m: 9 dashes reach 8.333, 10 reach 9.333.
    const auto r = interceptCycles(q, t, sp, Vec2(10, 0), Vec2::Zero());
    EXPECT_EQ(r.cycles, 10);
    // Facing away: one turn first.
    q.body_rad = core::kPi;
    EXPECT_EQ(interceptCycles(q, t, sp, Vec2(10, 0), Vec2::Zero()).cycles, 11);
}

TEST(worldmodel_Intercept, KickableNowAndRollingTowardUs) {
    core::ServerParams sp;
    const core::PlayerType t = core::defaultPlayerType(sp);
    InterceptQuery q;
    q.control_radius = t.kickableArea(sp);
    EXPECT_EQ(interceptCycles(q, t, sp, Vec2(0.8, 0), Vec2::Zero()).cycles, 0);
    const int still = interceptCycles(q, t, sp, Vec2(10, 0), Vec2::Zero()).cycles;
    const int toward = interceptCycles(q, t, sp, Vec2(10, 0), Vec2(-1.0, 0)).cycles;
    const int away = interceptCycles(q, t, sp, Vec2(10, 0), Vec2(1.0, 0)).cycles;
    EXPECT_LT(toward, still);
    EXPECT_GT(away, still);
    // A ball rolling away at 2.5 m/cycle stops 41.7 m further: still reachable, late.
    EXPECT_GT(interceptCycles(q, t, sp, Vec2(10, 0), Vec2(2.5, 0)).cycles, 40);
}

// A dribbler's run (no decay): a player 10 m up the run, standing, meets it where the two
// close: 0.8 m/cycle plus his dashes (0.6, 1.44, 2.376, 3.350, 4.340 m) over the 9.5 m gap
// beyond his 0.5 m reach: after 5 cycles (4.0 + 4.34 = 8.34 < 9.5), 6 (4.8 + 5.336 >= 9.5).
TEST(worldmodel_Intercept, ADribblersRunIsMetOnTheRun) {
    core::ServerParams sp;
    const core::PlayerType t = core::defaultPlayerType(sp);
    InterceptQuery q;
    q.pos = Vec2(-10.0, 0.0);
    q.control_radius = 0.5;
    const Vec2 start(0.0, 0.0), run(-0.8, 0.0);
    const InterceptResult r = interceptPath(q, t, sp, start, run, 40);
    EXPECT_EQ(r.cycles, 6);
    EXPECT_NEAR((r.point - (start + run * r.cycles)).norm(), 0.0, 1e-9);
    // The same run treated as a rolling ball would slow down and be met later.
    EXPECT_GT(interceptCycles(q, t, sp, start, run, 40).cycles, r.cycles);
    // From behind, at 2 m, he catches a 0.8 m/cycle run only with his 1.05 m/cycle cap.
    q.pos = Vec2(2.0, 0.0);
    const InterceptResult behind = interceptPath(q, t, sp, start, run, 40);
    EXPECT_GT(behind.cycles, r.cycles);
    // Too far behind for the horizon: never.
    q.pos = Vec2(30.0, 0.0);
    EXPECT_EQ(interceptPath(q, t, sp, start, run, 20).cycles, -1);
}

}  // namespace
}  // namespace fuzzball::wm
