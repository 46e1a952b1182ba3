// Turn, go-to and intercept against the server's physics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skills/body_intercept.hpp"
#include "skills/body_move.hpp"
#include "tests/skills/physics_harness.hpp"

namespace fuzzball {
namespace {

using core::Vec2;
using test::PhysicsHarness;

TEST(SkillsMove, TurnToAngleCompensatesInertia) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.player().vel = Vec2(0.3, 0.0);  // moving: inertia cuts the turn
    auto cmd = skills::turnToAngle(h.view(), 0.5);
    ASSERT_TRUE(cmd);
    h.command(*cmd);
    h.step();
    EXPECT_NEAR(h.player().body, 0.5, 1e-6);
}

TEST(SkillsMove, GoToPointArrivesAndStops) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ang(-core::kPi, core::kPi);
    for (int trial = 0; trial < 10; ++trial) {
        PhysicsHarness h(true, 100 + trial);
        h.addPlayer(Vec2(0.0, 0.0), ang(rng));
        const Vec2 target = core::polar(15.0, ang(rng));
        int c = 0;
        int arrived_at = -1;
        for (; c < 60; ++c) {
            auto cmd = skills::goToPoint(h.view(), target);
            if (!cmd && (h.player().pos - target).norm() < 0.6) {
                if (arrived_at < 0) arrived_at = c;
            }
            if (cmd) h.command(*cmd);
            h.step();
        }
        ASSERT_GE(arrived_at, 0) << "trial " << trial;
        // 15 m at about 1 m/cycle plus a turn or two.
        EXPECT_LT(arrived_at, 25) << "trial " << trial;
        EXPECT_LT((h.player().pos - target).norm(), 0.8) << "trial " << trial;
    }
}

TEST(SkillsMove, StaminaReserveIsKept) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(-50.0, 0.0), 0.0);
    skills::GoToOptions opt;
    opt.stamina_reserve = 3500.0;
    double min_stamina = 8000.0;
    for (int c = 0; c < 400; ++c) {
        // A point that is never reached: keeps the player running.
        auto cmd = skills::goToPoint(h.view(), h.player().pos + Vec2(20.0, 0.0), opt);
        if (cmd) h.command(*cmd);
        h.step();
        min_stamina = std::min(min_stamina, h.player().stamina);
    }
    EXPECT_GT(min_stamina, 3500.0 - 150.0);
    EXPECT_GT(h.player().pos.x(), -50.0 + 150.0);  // and it still ran a long way
}

TEST(SkillsIntercept, ReachesARollingBall) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ang(-core::kPi, core::kPi);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int reached = 0;
    const int trials = 30;
    for (int trial = 0; trial < trials; ++trial) {
        PhysicsHarness h(true, 200 + trial);
        h.addPlayer(Vec2(0.0, 0.0), ang(rng));
        h.ball.pos = core::polar(8.0 + 12.0 * u01(rng), ang(rng));
        // Rolling across or away at 1 .. 2 m/cycle.
        h.ball.vel = core::polar(1.0 + u01(rng), ang(rng));
        const auto plan0 = skills::selfIntercept(h.view());
        int c = 0;
        bool ok = false;
        for (; c < 80; ++c) {
            auto w = h.view();
            if (w.ballKickable()) {
                ok = true;
                break;
            }
            auto cmd = skills::interceptCommand(w);
            if (cmd) h.command(*cmd);
            h.step();
        }
        if (ok) ++reached;
        // The estimate must not be far off what it took.
        if (ok && plan0.reachable) {
            EXPECT_LE(c, plan0.cycles + 6) << "trial " << trial;
        }
    }
    EXPECT_GE(reached, trials - 1);
}

TEST(SkillsIntercept, EarliestPointIsOnTheBallPath) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 5.0), -core::kPi / 2);
    h.ball.pos = Vec2(-10.0, 0.0);
    h.ball.vel = Vec2(1.5, 0.0);
    auto plan = skills::selfIntercept(h.view());
    ASSERT_TRUE(plan.reachable);
    EXPECT_NEAR(plan.point.y(), 0.0, 1e-9);
    EXPECT_GT(plan.point.x(), -10.0);
    EXPECT_LT(plan.cycles, 15);
}

}  // namespace
}  // namespace fuzzball
