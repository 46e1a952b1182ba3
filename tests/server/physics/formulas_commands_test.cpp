// Command effects (dash legs, turn, turn_neck, kick, tackle, catch) against values computed
// by hand from reference 3.3 with the v19 defaults, incl. the noise the recordings cannot show.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

#include "server/physics/physics.hpp"
#include "tests/server/physics/formulas_fixture.hpp"

namespace fuzzball::server::physics {
namespace {

using core::deg2rad;
using core::kPi;
using core::rad2deg;
using testing::Fixture;

// ---- dash --------------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, DashFromRestMatchesReference) {
    Fixture f;
    setDash(f.p, f.sp, 100, 0);
    f.step();
    EXPECT_NEAR(f.p.pos.x(), 0.6, 1e-12);         // accel 1*100*1*0.006
    EXPECT_NEAR(f.p.vel.x(), 0.24, 1e-12);        // 0.6 * decay 0.4
    EXPECT_NEAR(f.p.stamina, 8000 - 100, 1e-12);  // 50 per leg
    updateStamina(f.p, f.sp);
    EXPECT_NEAR(f.p.stamina, 7945, 1e-12);
    EXPECT_NEAR(f.p.capacity, 130555, 1e-12);
    EXPECT_FALSE(f.p.left_leg.active || f.p.right_leg.active);
}

TEST(ServerPhysicsFormulas, DashDirectionRates) {
    core::ServerParams sp;
    EXPECT_DOUBLE_EQ(dashDirRate(sp, 0), 1.0);
    EXPECT_DOUBLE_EQ(dashDirRate(sp, 90), 0.4);
    EXPECT_DOUBLE_EQ(dashDirRate(sp, -90), 0.4);
    EXPECT_DOUBLE_EQ(dashDirRate(sp, 180), 0.7);
    EXPECT_DOUBLE_EQ(dashDirRate(sp, 45), 0.7);
    EXPECT_DOUBLE_EQ(dashDirRate(sp, -135), 0.55);
}

TEST(ServerPhysicsFormulas, DashArgumentsClampedAndRounded) {
    core::ServerParams sp;
    LegCommand leg;
    setLegDash(leg, sp, -100, 200);
    EXPECT_TRUE(leg.active);
    EXPECT_EQ(leg.power, 0.0);
    EXPECT_EQ(leg.dir_deg, 180.0);
    setLegDash(leg, sp, 150, 22.5);
    EXPECT_EQ(leg.power, 100.0);
    EXPECT_EQ(leg.dir_deg, 22.0);  // rint: ties to even
    setLegDash(leg, sp, 50, -23.5);
    EXPECT_EQ(leg.dir_deg, -24.0);
    setLegDash(leg, sp, std::numeric_limits<double>::quiet_NaN(), 10);
    EXPECT_EQ(leg.power, 0.0);  // NaN maps to the lower bound, as rcss::bound does
}

TEST(ServerPhysicsFormulas, ZeroPowerDashCountsButDoesNothing) {
    Fixture f;
    setDash(f.p, f.sp, -100, 0);
    EXPECT_TRUE(applyLegs(f.p, f.sp, f.rng));
    EXPECT_EQ(f.p.accel, Vec2(0, 0));
    EXPECT_EQ(f.p.stamina, 8000);
    EXPECT_FALSE(applyLegs(f.p, f.sp, f.rng));  // cleared
}

TEST(ServerPhysicsFormulas, OneLegDashTurnsOneRadian) {
    Fixture f;
    setLegDash(f.p.left_leg, f.sp, 100, 0);
    setLegDash(f.p.right_leg, f.sp, 0, 0);
    applyLegs(f.p, f.sp, f.rng);
    // v_l = 0.6 along the body, v_r = 0: omega = 0.6 / (2 * 0.3), push = mean = 0.3.
    EXPECT_NEAR(f.p.body_pending, 1.0, 1e-12);
    EXPECT_NEAR(f.p.accel.x(), 0.3, 1e-12);
    EXPECT_NEAR(f.p.stamina, 8000 - 50, 1e-12);
}

TEST(ServerPhysicsFormulas, RightLegAloneDoesNotTurn) {
    Fixture f;
    setLegDash(f.p.right_leg, f.sp, 100, 0);
    applyLegs(f.p, f.sp, f.rng);
    EXPECT_EQ(f.p.body_pending, 0.0);
    EXPECT_NEAR(f.p.accel.x(), 0.3, 1e-12);
}

TEST(ServerPhysicsFormulas, ExhaustedStaminaSplitsLegsUnevenly) {
    Fixture f;
    f.type.extra_stamina = 20;
    f.p.stamina = 0;
    setDash(f.p, f.sp, 100, 0);
    applyLegs(f.p, f.sp, f.rng);
    // C = 20; left = 20*50/100 = 10; right = 20*50/(10+50) = 16.667 (the server's order).
    const double a_l = 2 * 10.0 * 0.006, a_r = 2 * (20.0 * 50.0 / 60.0) * 0.006;
    EXPECT_NEAR(f.p.body_pending, (a_l - a_r) / 0.6, 1e-12);
    EXPECT_NEAR(f.p.accel.x(), (a_l + a_r) / 2.0 * std::cos(0.0), 1e-12);
    EXPECT_EQ(f.p.stamina, 0.0);
}

TEST(ServerPhysicsFormulas, BackDashAndSlownessOnTop) {
    Fixture f;
    setDash(f.p, f.sp, 100, 180);
    applyLegs(f.p, f.sp, f.rng);
    EXPECT_NEAR(f.p.accel.x(), -0.6 * 0.7, 1e-12);
    Fixture g;
    g.sp.slowness_on_top_for_left_team = 0.5;
    g.p.pos = Vec2(0, -1);
    setDash(g.p, g.sp, 100, 0);
    applyLegs(g.p, g.sp, g.rng);
    EXPECT_NEAR(g.p.accel.x(), 1.2, 1e-12);  // divided by 0.5
}

// ---- turn / neck -------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, TurnWithInertia) {
    Fixture f;
    turn(f.p, f.sp, 30, f.rng);
    EXPECT_NEAR(rad2deg(f.p.body_pending), 30.0, 1e-12);
    EXPECT_EQ(f.p.body, 0.0);  // committed in the movement step
    f.p.vel = Vec2(0.24, 0.0);
    turn(f.p, f.sp, 10, f.rng);
    EXPECT_NEAR(rad2deg(f.p.body_pending), 10.0 / (1.0 + 5.0 * 0.24), 1e-12);
    f.p.vel = Vec2(0, 0);
    turn(f.p, f.sp, 200, f.rng);
    EXPECT_NEAR(std::fabs(f.p.body_pending), kPi, 1e-12);
    movePlayer(f.p, f.sp, f.rng, nullptr);
    EXPECT_NEAR(std::fabs(f.p.body), kPi, 1e-12);
}

TEST(ServerPhysicsFormulas, TurnNoiseWithinTenPercent) {
    double lo = 2.0, hi = 0.0;
    for (unsigned seed = 1; seed <= 1000; ++seed) {
        Fixture f(true);
        f.rng.seed(seed);
        turn(f.p, f.sp, 60, f.rng);
        const double factor = f.p.body_pending / deg2rad(60);
        EXPECT_GE(factor, 0.9);
        EXPECT_LE(factor, 1.1);
        lo = std::min(lo, factor);
        hi = std::max(hi, factor);
    }
    EXPECT_LT(lo, 0.91);
    EXPECT_GT(hi, 1.09);
}

TEST(ServerPhysicsFormulas, TeamActuatorNoiseScalesRand) {
    core::ServerParams sp;
    sp.team_actuator_noise = true;
    sp.prand_factor_r = 2.0;
    sp.kick_rand_factor_l = 0.5;
    core::PlayerType t = core::defaultPlayerType(sp);
    PlayerBody p;
    p.type = &t;
    p.side = Side::Right;
    EXPECT_DOUBLE_EQ(playerRand(p, sp), 0.2);
    EXPECT_DOUBLE_EQ(kickRand(p, sp), 0.1);
    p.side = Side::Left;
    EXPECT_DOUBLE_EQ(playerRand(p, sp), 0.1);
    EXPECT_DOUBLE_EQ(kickRand(p, sp), 0.05);
}

TEST(ServerPhysicsFormulas, TurnNeckClamped) {
    Fixture f;
    turnNeck(f.p, f.sp, 100);
    EXPECT_NEAR(rad2deg(f.p.neck_pending), 90.0, 1e-12);
    f.p.neck = deg2rad(80);
    turnNeck(f.p, f.sp, -200);  // -180 after the moment clamp, -100 -> -90
    EXPECT_NEAR(rad2deg(f.p.neck_pending), -90.0, 1e-12);
}

// ---- kick --------------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, KickEffectivePower) {
    Fixture f;
    f.ball.pos = Vec2(0.5, 0.0);
    EXPECT_EQ(kick(f.p, f.ball, f.sp, 100, 0, f.rng), KickOutcome::Kicked);
    const double eff = 100 * 0.027 * (1.0 - 0.25 * 0.115 / 0.7);
    EXPECT_NEAR(f.ball.accel.x(), eff, 1e-12);
    EXPECT_NEAR(f.ball.accel.y(), 0.0, 1e-12);
    // Behind and at distance: both factors. Body 30°, ball at rel 150° (dir_diff 120°).
    Fixture g;
    g.p.body = deg2rad(30);
    g.ball.pos = core::polar(0.9, deg2rad(150));
    Vec2 applied;
    kick(g.p, g.ball, g.sp, 50, 45, g.rng, &applied);
    const double eff2 = 50 * 0.027 * (1.0 - 0.25 * (120.0 / 180.0) - 0.25 * (0.9 - 0.385) / 0.7);
    EXPECT_NEAR(applied.norm(), eff2, 1e-12);
    EXPECT_NEAR(rad2deg(core::angleOf(applied)), 75.0, 1e-9);
}

TEST(ServerPhysicsFormulas, KickNotKickableAndAccelCap) {
    Fixture f;
    f.ball.pos = Vec2(1.2, 0.0);
    EXPECT_EQ(kick(f.p, f.ball, f.sp, 100, 0, f.rng), KickOutcome::NotKickable);
    EXPECT_EQ(f.ball.accel, Vec2(0, 0));
    f.ball.pos = Vec2(0.4, 0.0);
    kick(f.p, f.ball, f.sp, 100, 0, f.rng);
    kick(f.p, f.ball, f.sp, 100, 0, f.rng);  // a second kicker in the same cycle
    EXPECT_GT(f.ball.accel.x(), 2.7);
    moveBall(f.ball, f.sp, f.rng);
    EXPECT_NEAR(f.ball.pos.x(), 0.4 + 2.7, 1e-12);  // the sum is capped by ball_accel_max
}

TEST(ServerPhysicsFormulas, KickNoiseBoundedByMaxRand) {
    double max_seen = 0.0, bound = 0.0;
    for (unsigned seed = 1; seed <= 1000; ++seed) {
        Fixture f;
        f.type.kick_rand = 0.1;
        f.rng.seed(seed);
        f.ball.pos = Vec2(0.5, 0.0);
        f.ball.vel = Vec2(1.0, 0.0);
        bound = kickMaxRand(f.p, f.ball, f.sp, 100);
        // 0.1 * 1 * ((0.5 + 0.25 * 0.115/0.7) + (0.5 + 0.5 * 1/(3*0.94)))
        EXPECT_NEAR(bound, 0.1 * ((0.5 + 0.25 * 0.115 / 0.7) + (0.5 + 0.5 / 2.82)), 1e-12);
        const double eff = kickEffectivePower(f.p, f.ball, f.sp, 100);
        kick(f.p, f.ball, f.sp, 100, 0, f.rng);
        const double noise = (f.ball.accel - Vec2(eff, 0.0)).norm();
        EXPECT_LE(noise, bound + 1e-12);
        max_seen = std::max(max_seen, noise);
    }
    EXPECT_GT(max_seen, 0.95 * bound);
}

// ---- tackle ------------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, TackleProbabilityAndPower) {
    Fixture f;
    f.type.kick_rand = 0.0;  // no tackle noise
    f.ball.pos = Vec2(0.5, 0.0);
    EXPECT_NEAR(tackleFailProbability(f.p, f.ball, f.sp, false), std::pow(0.25, 6), 1e-15);
    EXPECT_NEAR(tackleFailProbability(f.p, f.ball, f.sp, true), std::pow(0.25, 10), 1e-15);
    TackleOutcome out = tackle(f.p, f.ball, f.sp, 0, false, true, f.rng);
    ASSERT_TRUE(out.success);
    EXPECT_TRUE(out.ball_pushed);
    EXPECT_NEAR(f.ball.accel.x(), 100 * 0.027, 1e-12);

    Fixture g;
    g.type.kick_rand = 0.0;
    g.ball.pos = Vec2(0.6, 0.3);
    out = tackle(g.p, g.ball, g.sp, 90, false, true, g.rng);
    ASSERT_TRUE(out.success);
    const double factor = 1.0 - 0.5 * std::atan2(0.3, 0.6) / kPi;
    EXPECT_NEAR(g.ball.accel.norm(), 100 * 0.5 * 0.027 * factor, 1e-12);
    EXPECT_NEAR(rad2deg(core::angleOf(g.ball.accel)), 90.0, 1e-9);

    Fixture h;
    h.type.kick_rand = 0.0;
    h.ball.pos = Vec2(0.5, 0.0);
    out = tackle(h.p, h.ball, h.sp, -180, false, true, h.rng);
    EXPECT_TRUE(out.success);
    EXPECT_NEAR(h.ball.accel.norm(), 0.0, 1e-12);  // max_back_tackle_power 0
}

TEST(ServerPhysicsFormulas, TackleFailures) {
    Fixture f;
    f.ball.pos = Vec2(-0.6, 0.0);  // behind: tackle_back_dist 0
    const Rng before = f.rng;
    TackleOutcome out = tackle(f.p, f.ball, f.sp, 0, false, true, f.rng);
    EXPECT_FALSE(out.success);
    EXPECT_EQ(out.fail_probability, 1.0);
    EXPECT_TRUE(f.rng == before);  // no draw
    f.ball.pos = Vec2(2.1, 0.0);
    out = tackle(f.p, f.ball, f.sp, 0, false, true, f.rng);
    EXPECT_FALSE(out.success);
    EXPECT_GT(out.fail_probability, 1.0);
    EXPECT_EQ(f.ball.accel, Vec2(0, 0));
    // Success in a mode where the ball may not be played: no push.
    f.ball.pos = Vec2(0.5, 0.0);
    out = tackle(f.p, f.ball, f.sp, 0, false, false, f.rng);
    EXPECT_TRUE(out.success);
    EXPECT_FALSE(out.ball_pushed);
    EXPECT_EQ(f.ball.accel, Vec2(0, 0));
}

TEST(ServerPhysicsFormulas, TackleSuccessRateFollowsProbability) {
    // Ball at rel (1.8, 0): fail = 0.9^6 = 0.531.
    int success = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        Fixture f;
        f.rng.seed(static_cast<unsigned>(i + 1));
        f.ball.pos = Vec2(1.8, 0.0);
        success += tackle(f.p, f.ball, f.sp, 0, false, true, f.rng).success ? 1 : 0;
    }
    EXPECT_NEAR(static_cast<double>(success) / n, 1.0 - std::pow(0.9, 6), 0.03);
}

// ---- catch -------------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, CatchRectangle) {
    Fixture f;
    f.ball.pos = Vec2(1.0, 0.4);
    f.ball.vel = Vec2(-1.0, 0.0);
    EXPECT_EQ(goalieCatch(f.p, f.ball, f.sp, 0, f.rng), CatchOutcome::Caught);
    const double d = std::hypot(1.0, 0.4) - 0.385;
    EXPECT_NEAR((f.p.pos - core::polar(d, std::atan2(0.4, 1.0))).norm(), 0.0, 1e-12);
    EXPECT_NEAR(f.p.body_pending, std::atan2(0.4, 1.0), 1e-12);
    EXPECT_EQ(f.p.vel, Vec2(0, 0));
    EXPECT_EQ(f.ball.vel, Vec2(0, 0));

    Fixture g;
    g.ball.pos = Vec2(1.25, 0.0);  // beyond catchable_area_l 1.2
    EXPECT_EQ(goalieCatch(g.p, g.ball, g.sp, 0, g.rng), CatchOutcome::OutOfReach);
    g.ball.pos = Vec2(1.0, 0.55);  // wider than 1.0 / 2
    EXPECT_EQ(goalieCatch(g.p, g.ball, g.sp, 0, g.rng), CatchOutcome::OutOfReach);
    g.ball.pos = Vec2(-0.2, 0.0);  // behind
    EXPECT_EQ(goalieCatch(g.p, g.ball, g.sp, 0, g.rng), CatchOutcome::OutOfReach);
    g.ball.pos = Vec2(0.0, 0.8);
    EXPECT_EQ(goalieCatch(g.p, g.ball, g.sp, 180, g.rng), CatchOutcome::Caught);  // 180 -> 90
}

TEST(ServerPhysicsFormulas, CatchProbabilityBetweenRectanglesAndPunch) {
    // Stretch 1.3: l_max 1.56, l_min 0.84; ball at 1.2 -> p = 1 - 0.36/0.72 = 0.5.
    int caught = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        Fixture f;
        f.type.catchable_area_l_stretch = 1.3;
        f.rng.seed(static_cast<unsigned>(i + 1));
        f.ball.pos = Vec2(1.2, 0.0);
        f.ball.vel = Vec2(-1.0, 0.2);
        const CatchOutcome out = goalieCatch(f.p, f.ball, f.sp, 0, f.rng);
        if (out == CatchOutcome::Caught) {
            ++caught;
        } else {
            ASSERT_EQ(out, CatchOutcome::Missed);
            // The velocity component along the catch direction is mirrored.
            EXPECT_NEAR((f.ball.vel + f.ball.accel - Vec2(1.0, 0.2)).norm(), 0.0, 1e-12);
        }
    }
    EXPECT_NEAR(static_cast<double>(caught) / n, 0.5, 0.03);
    Fixture g;
    g.sp.catch_probability = 0.0;
    g.ball.pos = Vec2(0.8, 0.0);
    EXPECT_EQ(goalieCatch(g.p, g.ball, g.sp, 0, g.rng), CatchOutcome::Missed);
}

TEST(ServerPhysicsFormulas, HeldBallInFrontOfGoalie) {
    Fixture f;
    f.p.pos = Vec2(-47.4066, 0.0);
    f.p.body = deg2rad(90);
    placeHeldBall(f.p, f.ball, f.sp);
    EXPECT_NEAR((f.ball.pos - Vec2(-47.4066, 0.385)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace fuzzball::server::physics
