// Hold, dribble, pass, shoot, clear and the neck scan against the server's physics.
#include <gtest/gtest.h>

#include <cmath>

#include "skills/body_ball.hpp"
#include "skills/body_intercept.hpp"
#include "skills/neck_view.hpp"
#include "tests/skills/physics_harness.hpp"

namespace fuzzball {
namespace {

using core::Vec2;
using test::PhysicsHarness;

TEST(SkillsBall, PassArrivesCatchable) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.3);
    h.ball.pos = Vec2(0.55, 0.1);
    const Vec2 receiver(18.0, 7.0);
    for (int c = 0; c < 4 && h.view().ballKickable(); ++c) {
        auto plan = skills::pass(h.view(), receiver);
        ASSERT_TRUE(plan);
        h.command(plan->command);
        h.step();
    }
    // Follow the ball until it is closest to the receiver.
    double best = 1e9, speed = 0.0;
    for (int c = 0; c < 80; ++c) {
        const double d = (h.ball.pos - receiver).norm();
        if (d < best) {
            best = d;
            speed = h.ball.vel.norm();
        }
        h.step();
    }
    EXPECT_LT(best, 1.0);
    EXPECT_GT(speed, 0.4);
    EXPECT_LT(speed, 1.4);  // a receiver stops that without trouble
}

TEST(SkillsBall, ShootIsFastAndOnTarget) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(35.0, 5.0), 0.0);
    h.ball.pos = Vec2(35.6, 5.0);
    const Vec2 goal_point(52.5, -4.0);
    for (int c = 0; c < 4 && h.view().ballKickable(); ++c) {
        auto plan = skills::shoot(h.view(), goal_point);
        ASSERT_TRUE(plan);
        h.command(plan->command);
        h.step();
    }
    EXPECT_GT(h.ball.vel.norm(), 2.0);
    for (int c = 0; c < 30 && h.ball.pos.x() < 52.5; ++c) h.step();
    EXPECT_GE(h.ball.pos.x(), 52.5);
    EXPECT_NEAR(h.ball.pos.y(), -4.0, 0.7);
}

TEST(SkillsBall, DribbleKeepsTheBallAndMovesForward) {
    PhysicsHarness h(true, 9);
    h.addPlayer(Vec2(-20.0, 0.0), 1.0);  // facing off the dribble direction
    h.ball.pos = Vec2(-19.5, 0.1);
    double max_sep = 0.0;
    for (int c = 0; c < 60; ++c) {
        auto w = h.view();
        auto cmd = skills::dribble(w, 0.0);
        if (cmd) h.command(*cmd);
        h.step();
        if (c > 5) max_sep = std::max(max_sep, (h.ball.pos - h.player().pos).norm());
    }
    EXPECT_GT(h.player().pos.x(), -20.0 + 25.0);  // about half the running speed or better
    EXPECT_LT(std::abs(h.ball.pos.y()), 4.0);
    EXPECT_LT(max_sep, 6.0);  // never lost the ball
    EXPECT_EQ(h.ball_collisions, 0);
}

TEST(SkillsBall, HoldKeepsTheBallAwayFromAnOpponent) {
    PhysicsHarness h(true, 4);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.addPlayer(Vec2(1.6, 0.4), core::kPi, true);  // an opponent right in front
    h.ball.pos = Vec2(0.6, 0.2);
    int kickable = 0;
    double min_opp = 1e9;
    for (int c = 0; c < 30; ++c) {
        auto w = h.view();
        if (w.ballKickable()) ++kickable;
        auto cmd = skills::holdBall(w, Vec2(52.5, 0.0));
        if (cmd) h.command(*cmd);
        h.step();
        if (c > 2) min_opp = std::min(min_opp, (h.ball.pos - h.player(1).pos).norm());
    }
    EXPECT_GE(kickable, 28);
    EXPECT_GT(min_opp, 1.3);  // out of the opponent's kickable area after the first move
}

TEST(SkillsBall, ClearGoesFarAndAwayFromOpponents) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(-40.0, 0.0), 0.0);
    h.addPlayer(Vec2(-30.0, 0.0), core::kPi, true);  // blocks straight ahead
    h.ball.pos = Vec2(-39.4, 0.0);
    for (int c = 0; c < 4 && h.view().ballKickable(); ++c) {
        auto plan = skills::clearBall(h.view());
        ASSERT_TRUE(plan);
        h.command(plan->command);
        h.step();
    }
    EXPECT_GT(h.ball.vel.norm(), 2.0);
    for (int c = 0; c < 10; ++c) h.step();
    EXPECT_GT((h.ball.pos - Vec2(-40.0, 0.0)).norm(), 15.0);
    // It did not go through the opponent at (-30, 0).
    EXPECT_GT(std::abs(h.ball.pos.y()), 3.0);
}

TEST(SkillsBall, ConeCountsAndClearLine) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.addPlayer(Vec2(10.0, 1.0), 0.0, true);
    h.addPlayer(Vec2(10.0, 8.0), 0.0, true);
    h.ball.pos = Vec2(0.5, 0.0);
    auto w = h.view();
    // 45-degree cone (22.5 each side) to (20, 0): only the first is inside.
    EXPECT_EQ(skills::opponentsInCone(w, w.self.pos, Vec2(20.0, 0.0), core::deg2rad(22.5)), 1);
    EXPECT_FALSE(skills::lineIsClear(w, w.ball.pos, Vec2(20.0, 0.0), 2.0));
    EXPECT_TRUE(skills::lineIsClear(w, w.ball.pos, Vec2(0.0, -20.0), 2.0));
}

TEST(SkillsNeck, LooksAtANearBallWithinTheNeckRange) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.ball.pos = Vec2(5.0, 5.0);  // 45 degrees to the right
    auto w = h.view();
    auto neck = skills::neckScan(w, skills::bodyAfter(w, std::nullopt));
    h.neck(neck);
    h.step();
    EXPECT_NEAR(h.player().neck, core::kPi / 4, 1e-6);
}

}  // namespace
}  // namespace fuzzball
