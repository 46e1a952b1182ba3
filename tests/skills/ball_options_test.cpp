// The pass evaluator: a pass one kick cannot send at the wanted speed is offered as the slower
// pass one kick can send now, when that one still arrives fast enough and is safe; otherwise
// it is judged as leaving later.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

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

// An opponent of unknown type is judged as the type the view assumes for him: assumed the
// fastest of the server's types (here 1.2 m/cycle against type 0's 1.0) he reaches the pass
// sooner, so the same pass is safe by fewer cycles.
TEST(SkillsPassOptions, AnOpponentOfUnknownTypeIsJudgedAsTheAssumedType) {
    skills::OptionParams p;
    p.through_passes = false;
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.addPlayer(Vec2(20.0, 0.0), core::kPi);
    h.addPlayer(Vec2(10.0, 9.0), -core::kPi / 2.0, true);
    h.ball.pos = Vec2(0.7, 0.0);
    core::PlayerType fast = h.type;
    fast.id = 1;
    fast.dash_power_rate = 0.0072;
    fast.player_speed_max = 1.2;
    const std::vector<core::PlayerType> types{h.type, fast};
    skills::WorldView w = h.view();
    w.player_types = &types;
    ASSERT_EQ(w.opponents.at(0).type_id, -1);
    const auto as_default = skills::bestPassTo(w, p, 0);
    w.unknown_type = core::fastestType(types, h.sp);
    ASSERT_EQ(w.unknown_type->id, 1);
    const auto as_fastest = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(as_default);
    const int fastest_margin = as_fastest ? as_fastest->margin_cycles : -1;
    std::printf("margin: %d cycles against type 0, %d against the fastest\n", as_default->margin_cycles,
                fastest_margin);
    EXPECT_LT(fastest_margin, as_default->margin_cycles);
}

// A free receiver: the through pass gains more ground and is chosen while it is safe by
// through_extra_safety_cycles more than a plain pass; asked for more than its margin, the
// plain pass to his feet is chosen instead, and without through passes it is the only one.
TEST(SkillsPassOptions, AThroughPassMustBeSafeByItsExtraMargin) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(0.0, 0.0), 0.0);
    h.addPlayer(Vec2(15.0, 0.0), core::kPi);
    h.addPlayer(Vec2(30.0, 6.0), core::kPi, true);
    h.ball.pos = Vec2(0.7, 0.0);
    const skills::WorldView w = h.view();
    skills::OptionParams p;
    const auto through = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(through);
    ASSERT_TRUE(through->through) << "the scene must make the through pass the better one";
    p.through_extra_safety_cycles = through->margin_cycles - p.pass_safety_cycles;
    const auto still = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(still);
    EXPECT_TRUE(still->through) << "safe by exactly the extra margin";
    p.through_extra_safety_cycles += 1;
    const auto plain = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(plain);
    EXPECT_FALSE(plain->through);
    EXPECT_LT((plain->target - w.teammates[0].pos).norm(), 0.01);
    p.through_extra_safety_cycles = 0;
    p.through_passes = false;
    const auto off = skills::bestPassTo(w, p, 0);
    ASSERT_TRUE(off);
    EXPECT_FALSE(off->through);
}

}  // namespace
}  // namespace fuzzball
