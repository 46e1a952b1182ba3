// Hold, dribble, pass, shoot, clear and the neck scan against the server's physics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "skills/ball_push.hpp"
#include "skills/body_ball.hpp"
#include "skills/body_intercept.hpp"
#include "skills/body_move.hpp"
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
    // It reaches the receiver (0.1 m measured) with the end speed the skill aims at
    // (kPassEndSpeed, 0.9 m/cycle; 0.906 measured), within a cycle's decay either way.
    std::printf("pass to 19.3 m: closest %.3f m at %.3f m/cycle\n", best, speed);
    EXPECT_LT(best, 0.3);
    EXPECT_NEAR(speed, skills::kPassEndSpeed, 0.06);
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
    std::printf("dribble 60 cycles: %.2f m forward, widest gap %.2f m, ball y %.2f\n",
                h.player().pos.x() + 20.0, max_sep, h.ball.pos.y());
    // 39 m measured: well over half the top speed (1.05 m/cycle) with the ball.
    EXPECT_GT(h.player().pos.x(), -20.0 + 32.0);
    EXPECT_LT(std::abs(h.ball.pos.y()), 2.0);
    // Never lost the ball: each kick sends it 3 m ahead of where he is and he catches up, the
    // gap at most 1.4 m measured; 2 m allowed.
    EXPECT_LT(max_sep, 2.0);
    EXPECT_EQ(h.ball_collisions, 0);
}

// The opponent runs past right in front of the holder (from 4 m to his left to 4 m to his
// right, 1 m ahead): the holder has to move the ball round himself, away from him, as he
// passes. (The skill takes the opponent where he is now, not where he will be: one pressing
// into the holder every cycle reaches the ball, which this test does not ask for.)
TEST(SkillsBall, HoldKeepsTheBallAwayFromAnOpponent) {
    PhysicsHarness h(true, 4);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    const double path_x = 1.0;  // 0.4 m beyond the ball
    h.addPlayer(Vec2(path_x, 4.0), -core::kPi / 2, true);
    h.ball.pos = Vec2(0.6, 0.2);
    skills::GoToOptions run;
    run.dist_tolerance_m = 0.0;
    run.stop_at_target = false;
    int kickable = 0;
    double min_opp = 1e9;
    for (int c = 0; c < 30; ++c) {
        auto w = h.view();
        if (w.ballKickable()) ++kickable;
        auto cmd = skills::holdBall(w, Vec2(52.5, 0.0));
        if (cmd) h.command(*cmd);
        if (auto o = skills::goToPoint(h.view(1), Vec2(path_x, -40.0), run)) h.command(*o, 1);
        h.step();
        min_opp = std::min(min_opp, (h.ball.pos - h.player(1).pos).norm());
    }
    std::printf("hold vs an opponent running past: kickable %d/30, nearest %.2f m, opponent at y %.1f\n",
                kickable, min_opp, h.player(1).pos.y());
    EXPECT_LT(h.player(1).pos.y(), -4.0);  // he really ran past
    EXPECT_GE(kickable, 28);
    EXPECT_GT(min_opp, h.opp_type.kickableArea(h.sp) + 0.1);  // never within his reach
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

// Under pressure (an opponent next to the ball), with a teammate free out wide: one kick,
// now, that he collects first; with nobody to collect it, one kick into the most room.
TEST(SkillsBall, APressedClearGoesToAFreeTeammateInOneKick) {
    for (bool with_mate : {true, false}) {
        PhysicsHarness h(false);
        h.addPlayer(Vec2(-40.0, 0.0), 0.0);
        h.addPlayer(Vec2(-38.6, 0.6), core::kPi, true);  // can play the ball next cycle
        for (double y : {-8.0, 0.0, 8.0}) h.addPlayer(Vec2(-22.0, y), core::kPi, true);
        if (with_mate) h.addPlayer(Vec2(-34.0, -22.0), 0.0);
        h.ball.pos = Vec2(-39.4, 0.0);
        const auto plan = skills::clearBall(h.view());
        ASSERT_TRUE(plan);
        h.command(plan->command);
        ASSERT_EQ(h.kicks, 1);
        h.step();
        EXPECT_FALSE(h.view().ballKickable()) << "no second kick with an opponent this close";
        const skills::PushJudgement j = skills::judgePush(h.view(), h.ball.vel);
        if (with_mate) {
            EXPECT_TRUE(j.ours) << "ball velocity " << h.ball.vel.transpose();
            EXPECT_LT(h.ball.vel.y(), -0.5);
        } else {
            EXPECT_FALSE(j.ours);
            EXPECT_GT(h.ball.vel.norm(), 1.5);
        }
    }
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

// Nearer than look_within_m the ball stays in view; further, a fresh ball leaves the neck to
// sweep (its first target: the neck's lower limit), a stale one brings it back.
TEST(SkillsNeck, ABallBeyondTheLookDistanceLeavesTheNeckToSweep) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.ball.pos = Vec2(5.0, 5.0);
    auto w = h.view();
    w.time = 0;  // the sweep's phase 0: the lower limit
    w.ball.pos_age_cycles = 0;
    const double ball_neck = core::kPi / 4;
    EXPECT_NEAR(skills::neckAfter(w, skills::neckScan(w, 0.0, 2, 2, 15.0)), ball_neck, 1e-6);
    EXPECT_NEAR(skills::neckAfter(w, skills::neckScan(w, 0.0, 2, 2, 5.0)),
                core::deg2rad(w.params().minneckang), 1e-6);
    w.ball.pos_age_cycles = 3;
    EXPECT_NEAR(skills::neckAfter(w, skills::neckScan(w, 0.0, 2, 2, 5.0)), ball_neck, 1e-6);
}

// The view: normal unless wide_beyond_m is set and the ball is further; a change_view only
// when the current width differs; the see period follows the width.
TEST(SkillsView, WideWithTheBallFarAndAChangeOnlyWhenNeeded) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.ball.pos = Vec2(30.0, 0.0);
    auto w = h.view();
    EXPECT_EQ(skills::viewFor(w, 0.0), core::cmd::ViewWidth::Normal);
    EXPECT_EQ(skills::viewFor(w, 25.0), core::cmd::ViewWidth::Wide);
    EXPECT_EQ(skills::viewFor(w, 35.0), core::cmd::ViewWidth::Normal);
    EXPECT_FALSE(skills::changeViewTo(core::cmd::ViewWidth::Wide, core::msg::ViewWidth::Wide));
    const auto v = skills::changeViewTo(core::cmd::ViewWidth::Wide, core::msg::ViewWidth::Normal);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->width, core::cmd::ViewWidth::Wide);
    EXPECT_TRUE(skills::changeViewTo(core::cmd::ViewWidth::Narrow, core::msg::ViewWidth::Normal));
    EXPECT_EQ(skills::seePeriodCycles(core::msg::ViewWidth::Narrow), 1);
    EXPECT_EQ(skills::seePeriodCycles(core::msg::ViewWidth::Normal), 2);
    EXPECT_EQ(skills::seePeriodCycles(core::msg::ViewWidth::Wide), 3);
}

}  // namespace
}  // namespace fuzzball
