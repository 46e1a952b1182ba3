// The tackle skill: its hit chance is the server's rule, it is taken only when likely to hit
// and with no opponent in the line, and a hit sends the ball toward their goal.
#include <gtest/gtest.h>

#include <cmath>

#include "skills/body_tackle.hpp"
#include "tests/skills/physics_harness.hpp"

namespace fuzzball {
namespace {

using core::Vec2;
using test::PhysicsHarness;

TEST(SkillsTackle, ProbabilityIsTheServersRule) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    // 1 m straight ahead: 1 - (1/2)^6.
    h.ball.pos = Vec2(1.0, 0.0);
    EXPECT_NEAR(skills::tackleProbability(h.view()), 1.0 - std::pow(0.5, 6), 1e-9);
    // 1 m ahead, 0.625 m aside: 1 - (1/2)^6 - (1/2)^6.
    h.ball.pos = Vec2(1.0, 0.625);
    EXPECT_NEAR(skills::tackleProbability(h.view()), 1.0 - 2.0 * std::pow(0.5, 6), 1e-9);
    // Behind the player (tackle_back_dist 0) and beyond tackle_dist: no chance.
    h.ball.pos = Vec2(-0.5, 0.0);
    EXPECT_EQ(skills::tackleProbability(h.view()), 0.0);
    h.ball.pos = Vec2(2.1, 0.0);
    EXPECT_EQ(skills::tackleProbability(h.view()), 0.0);
}

TEST(SkillsTackle, OnlyWhenLikelyToHit) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.addPlayer(Vec2(2.4, 0.8), core::kPi, true);
    h.ball.pos = Vec2(1.9, 0.0);  // 1 - 0.95^6 = 0.26
    EXPECT_FALSE(skills::planTackle(h.view(), 0.6));
    EXPECT_TRUE(skills::planTackle(h.view(), 0.2));
    h.ball.pos = Vec2(1.2, 0.0);  // 0.95
    EXPECT_TRUE(skills::planTackle(h.view(), 0.6));
}

TEST(SkillsTackle, NeverThroughAnOpponentInTheLine) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.addPlayer(Vec2(0.7, 0.1), core::kPi, true);  // between us and the ball
    h.ball.pos = Vec2(1.4, 0.0);
    EXPECT_TRUE(skills::opponentInTackleLine(h.view()));
    EXPECT_FALSE(skills::planTackle(h.view(), 0.5));
}

// Through an opponent only where allowed: anywhere, or (the foul there is an indirect free
// kick in front of our goal) outside our penalty area; never when told never.
TEST(SkillsTackle, ThroughAnOpponentWhereAllowed) {
    for (const double x : {0.0, -45.0}) {
        SCOPED_TRACE(x);
        PhysicsHarness h(false);
        h.addPlayer(Vec2(x, 0.0), 0.0);
        h.addPlayer(Vec2(x + 0.7, 0.1), core::kPi, true);
        h.ball.pos = Vec2(x + 1.4, 0.0);
        ASSERT_TRUE(skills::opponentInTackleLine(h.view()));
        EXPECT_FALSE(skills::planTackle(h.view(), 0.5, skills::TackleThrough::Never));
        EXPECT_TRUE(skills::planTackle(h.view(), 0.5, skills::TackleThrough::Always));
        EXPECT_EQ(skills::planTackle(h.view(), 0.5, skills::TackleThrough::OutsideOurArea).has_value(),
                  x > -36.0);
    }
}

// Facing our own goal in our half, with the ball in front: the tackle still sends the ball
// away from our goal (the power falls with the angle, but never backwards).
TEST(SkillsTackle, AHitClearsTowardTheirGoal) {
    for (double body : {0.0, core::kPi / 2.0, core::kPi}) {
        PhysicsHarness h(false, 3);
        h.addPlayer(Vec2(-30.0, 0.0), body);
        h.addPlayer(Vec2(-30.0, 0.0) + core::polar(2.2, body), body + core::kPi, true);
        h.ball.pos = Vec2(-30.0, 0.0) + core::polar(1.0, body);
        const auto plan = skills::planTackle(h.view(), 0.8);
        ASSERT_TRUE(plan) << "body " << body;
        EXPECT_GE(plan->ball_vel.x(), 0.0) << "body " << body;
        for (int tries = 0; tries < 20 && h.tackles == 0; ++tries) h.command(plan->command);
        ASSERT_EQ(h.tackles, 1);
        h.step();
        EXPECT_GT(h.ball.pos.x(), -30.0 + std::cos(body) * 1.0) << "body " << body;
        EXPECT_GT(h.ball.vel.x(), 0.0) << "body " << body;
        // The plan's prediction is the server's push (no noise in this harness).
        EXPECT_NEAR((h.ball.vel - plan->ball_vel * h.sp.ball_decay).norm(), 0.0, 1e-6) << "body " << body;
    }
}

// Straight ahead three opponents wait for the ball; a teammate stands free to the left. The
// tackle goes to him, and the same scene without him clears forward again.
TEST(SkillsTackle, ToATeammateRatherThanToTheirDefenders) {
    for (bool with_mate : {true, false}) {
        PhysicsHarness h(false);
        h.addPlayer(Vec2(0.0, 0.0), 0.0);
        h.addPlayer(Vec2(2.0, 0.0), core::kPi, true);  // about to play the ball
        h.ball.pos = Vec2(1.0, 0.0);
        for (double y : {-6.0, 0.0, 6.0}) h.addPlayer(Vec2(18.0, y), core::kPi, true);
        if (with_mate) h.addPlayer(Vec2(4.0, -15.0), core::kPi / 2.0);
        const auto plan = skills::planTackle(h.view(), 0.8);
        ASSERT_TRUE(plan);
        const skills::WorldView w = h.view();
        const wm::InterceptTable t =
            w.interceptsFor(w.ball.pos + plan->ball_vel, plan->ball_vel * h.sp.ball_decay, false);
        if (with_mate) {
            EXPECT_LT(plan->ball_vel.y(), -0.5) << "toward the teammate";
            EXPECT_LT(t.teammateCycles() + 1, t.opponentCycles());
        } else {
            EXPECT_GT(plan->ball_vel.x(), 2.0) << "as far forward as the push goes";
        }
    }
}

}  // namespace
}  // namespace fuzzball
