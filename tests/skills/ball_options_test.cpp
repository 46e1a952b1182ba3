// The pass evaluator: a pass one kick cannot send at the wanted speed is offered as the slower
// pass one kick can send now, when that one still arrives fast enough and is safe; otherwise
// it is judged as leaving later.
#include <gtest/gtest.h>

#include <cmath>

#include "skills/ball_options.hpp"
#include "skills/body_ball.hpp"
#include "skills/body_kick.hpp"
#include "tests/skills/physics_harness.hpp"

namespace fuzzball {
namespace {

using core::Vec2;
using test::PhysicsHarness;

// The ball beside and a little behind the kicker: a poor kick rate, one kick cannot give a
// 20 m pass its full speed.
PhysicsHarness awkwardBall() {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.addPlayer(Vec2(20.0, 0.0), core::kPi);  // the receiver
    h.ball.pos = Vec2(-0.1, 0.9);
    return h;
}

TEST(SkillsPassOptions, AnAwkwardBallIsPassedInOneKickSlower) {
    PhysicsHarness h = awkwardBall();
    const skills::WorldView w = h.view();
    skills::OptionParams p;
    p.through_passes = false;
    const double wanted = (20.0 - 0.0) * (1.0 - h.sp.ball_decay) + p.pass_end_speed;
    const double one_kick = skills::oneKickMaxSpeed(w, w.teammates[0].pos);
    ASSERT_LT(one_kick, wanted - 0.1) << "the scene must need more than one kick";
    const auto o = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(o);
    EXPECT_LE(o->first_speed, one_kick + 1e-6);
    EXPECT_LT(o->end_speed, p.pass_end_speed);
    EXPECT_GE(o->end_speed, p.min_end_speed);
    // Played as offered, it is one kick.
    const auto plan = skills::pass(w, o->target, o->end_speed);
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->steps, 1);
    h.command(plan->command);
    h.step();
    EXPECT_FALSE(h.view().ballKickable());
    EXPECT_NEAR(h.ball.vel.norm(), o->first_speed * h.sp.ball_decay, 0.05);
}

// An opponent near the pass line: the fast pass is safe by 5 cycles if it could leave now, by
// too little if it leaves 4 cycles later, so without the slow one-kick pass there is no pass at all.
TEST(SkillsPassOptions, APassOfSeveralKicksMustBeSafeForLonger) {
    skills::OptionParams p;
    p.through_passes = false;
    PhysicsHarness h = awkwardBall();
    h.addPlayer(Vec2(10.0, 8.0), -core::kPi / 2.0, true);
    const skills::WorldView w = h.view();
    const auto slow = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(slow) << "the one-kick pass is safe";
    p.min_end_speed = 3.0;  // no slow pass: the wanted speed in several kicks
    p.multi_kick_delay_cycles = 0;
    const auto now = skills::bestPassTo(w, p, 0);
    p.multi_kick_delay_cycles = 4;
    const auto later = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(now) << "safe if it could leave at once";
    EXPECT_FALSE(later) << "margin " << now->margin_cycles;
}

}  // namespace
}  // namespace fuzzball
