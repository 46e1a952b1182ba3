// Turn, go-to and intercept against the server's physics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <variant>
#include <vector>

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

// Backwards and sideways to a spot near the goal, the ball up the field: the player gets there
// without once turning the ball out of sight (within 90 degrees of the body), where a plain
// go-to-point turns its back on it. A ball far off the body is turned to first.
TEST(SkillsMove, GoToPointFacingKeepsTheBallInFront) {
    const Vec2 ball(-30.0, 0.0);
    for (const Vec2& target : {Vec2(-51.0, 3.0), Vec2(-48.0, -4.0), Vec2(-50.5, 0.0)}) {
        PhysicsHarness h(true, 7);
        h.addPlayer(Vec2(-47.0, 0.0), 0.0);
        h.ball.pos = ball;
        double worst = 0.0;
        int arrived_at = -1;
        for (int c = 0; c < 30 && arrived_at < 0; ++c) {
            auto cmd = skills::goToPointFacing(h.view(), target, ball, core::deg2rad(60.0));
            if (!cmd) arrived_at = c;
            else h.command(*cmd);
            h.step();
            worst = std::max(worst, std::abs(core::normalizeAngle(core::angleOf(ball - h.player().pos) -
                                                                  h.player().body)));
        }
        EXPECT_GE(arrived_at, 0) << target.transpose();
        EXPECT_LT(arrived_at, 15) << target.transpose();
        EXPECT_LT((h.player().pos - target).norm(), 0.8) << target.transpose();
        EXPECT_LT(worst, core::deg2rad(60.0)) << target.transpose();
        // The plain skill turns toward the spot, away from the ball.
        PhysicsHarness plain(false);
        plain.addPlayer(Vec2(-47.0, 0.0), 0.0);
        plain.ball.pos = ball;
        skills::GoToOptions no_back;
        no_back.allow_back_dash = false;
        plain.command(*skills::goToPoint(plain.view(), target, no_back));
        plain.step();
        EXPECT_GT(std::abs(core::normalizeAngle(core::angleOf(ball - plain.player().pos) - plain.player().body)),
                  core::deg2rad(90.0)) << target.transpose();
    }
    PhysicsHarness h(false);
    h.addPlayer(Vec2(-47.0, 0.0), core::kPi);  // back to the ball
    h.ball.pos = ball;
    const auto first = skills::goToPointFacing(h.view(), Vec2(-50.0, 0.0), ball, core::deg2rad(60.0));
    ASSERT_TRUE(first);
    EXPECT_TRUE(std::holds_alternative<core::cmd::Turn>(*first));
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

struct ChaseRun {
    int predicted = -1;  // the table's cycles at the start (-1: unreachable)
    int taken = -1;      // cycles until the ball was kickable (-1: not within the horizon)
};

// A chaser: the body command for this cycle (nothing: wait).
using Chaser = std::function<std::optional<skills::BodyCommand>(const skills::WorldView&)>;

std::optional<skills::BodyCommand> interceptSkill(const skills::WorldView& w) {
    return skills::interceptCommand(w);
}

// The naive chaser: turn to where the ball is now, then dash at it at full power.
std::optional<skills::BodyCommand> turnThenDashAtTheBall(const skills::WorldView& w) {
    constexpr double kAimToleranceRad = 0.25;  // goToPoint's default: a turn only when well off
    if (auto turn = skills::turnToPoint(w, w.ball.pos, kAimToleranceRad)) return turn;
    return skills::dashCommand(100.0);
}

// A random rolling ball (8..20 m away, 1..2 m/cycle across or away) chased by `chaser`. The
// balls and the player's start depend on the trial only, not on the chaser.
std::vector<ChaseRun> chaseRolledBalls(bool noise, int trials,
                                       const Chaser& chaser = interceptSkill, int horizon = 60) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ang(-core::kPi, core::kPi);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<ChaseRun> runs;
    for (int trial = 0; trial < trials; ++trial) {
        PhysicsHarness h(noise, 200 + trial);
        h.addPlayer(Vec2(0.0, 0.0), ang(rng));
        h.ball.pos = core::polar(8.0 + 12.0 * u01(rng), ang(rng));
        h.ball.vel = core::polar(1.0 + u01(rng), ang(rng));
        const auto plan0 = skills::selfIntercept(h.view());
        ChaseRun r;
        r.predicted = plan0.reachable ? plan0.cycles : -1;
        for (int c = 0; c < horizon && r.taken < 0; ++c) {
            auto w = h.view();
            if (w.ballKickable()) {
                r.taken = c;
                break;
            }
            if (auto cmd = chaser(w)) h.command(*cmd);
            h.step();
        }
        runs.push_back(r);
    }
    return runs;
}

// The intercept table's prediction for self is what the intercept skill then takes: without
// noise within two cycles (a naive chaser running at the ball's current position is far
// slower on crossing balls and fails this).
TEST(SkillsIntercept, PredictedCycleIsTheCycleTakenWithoutNoise) {
    const auto runs = chaseRolledBalls(false, 30);
    int predicted = 0;
    for (size_t i = 0; i < runs.size(); ++i) {
        if (runs[i].predicted < 0) continue;
        ++predicted;
        ASSERT_GE(runs[i].taken, 0) << "trial " << i;
        EXPECT_NEAR(runs[i].taken, runs[i].predicted, 2) << "trial " << i;
    }
    EXPECT_GE(predicted, 20);
}

// With the server's noise (ball and player movement) the ball drifts off its predicted path:
// within 2 cycles for short chases, within 2 cycles plus 10% for long ones, in at least 90 %
// of the chases (2 of 30 at these seeds overshoot the last step and come back late: 22
// cycles for a predicted 6, 20 for 15).
TEST(SkillsIntercept, PredictedCycleHoldsUnderNoise) {
    const auto runs = chaseRolledBalls(true, 30);
    int predicted = 0, reached = 0, on_time = 0;
    for (size_t i = 0; i < runs.size(); ++i) {
        if (runs[i].predicted < 0) {
            EXPECT_FALSE(runs[i].taken >= 0 && runs[i].taken < 30)
                << "trial " << i << ": reached in " << runs[i].taken << " but predicted unreachable";
            continue;
        }
        ++predicted;
        if (runs[i].taken < 0) continue;
        ++reached;
        if (std::abs(runs[i].taken - runs[i].predicted) <= 2.0 + 0.1 * runs[i].predicted) ++on_time;
    }
    EXPECT_GE(predicted, 20);
    EXPECT_GE(reached, predicted - 1);
    EXPECT_GE(on_time, (reached * 9 + 9) / 10) << on_time << " of " << reached << " on time";
}

// The skill against the naive chaser (turn to the ball, dash at it), on the same 30 balls
// without noise, a ball not reached within 100 cycles counting as 100: the skill takes at
// most 75 % of the naive chaser's cycles in all (measured 698 of 1017, 69 %; faster on every
// ball, by 2 to 25 cycles) and is never more than a cycle slower on any ball.
TEST(SkillsIntercept, BeatsTurningAndDashingAtTheBall) {
    constexpr int kBalls = 30, kHorizon = 100;
    const auto skill = chaseRolledBalls(false, kBalls, interceptSkill, kHorizon);
    const auto naive = chaseRolledBalls(false, kBalls, turnThenDashAtTheBall, kHorizon);
    auto cycles = [](const ChaseRun& r) { return r.taken < 0 ? kHorizon : r.taken; };
    int skill_total = 0, naive_total = 0, skill_faster = 0;
    for (int i = 0; i < kBalls; ++i) {
        const int s = cycles(skill[i]), n = cycles(naive[i]);
        skill_total += s;
        naive_total += n;
        if (s < n) ++skill_faster;
        EXPECT_LE(s, n + 1) << "ball " << i << ": the skill took " << s
                            << " cycles, the naive chaser " << n;
    }
    std::printf(
        "intercept skill %d cycles in all, naive chaser %d; the skill faster on %d of %d balls\n",
        skill_total, naive_total, skill_faster, kBalls);
    EXPECT_LE(skill_total * 100, naive_total * 75);
}

// Who is first: the table's ranking matches a race between two players running the skill.
TEST(SkillsIntercept, TableNamesTheFirstOfTwoChasers) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-15.0, 15.0);
    int agree = 0, races = 0;
    for (int trial = 0; trial < 20; ++trial) {
        PhysicsHarness h(false);
        h.addPlayer(Vec2(u(rng), u(rng)), 0.0);
        h.addPlayer(Vec2(u(rng), u(rng)), core::kPi);
        h.ball.pos = Vec2(0.0, 0.0);
        h.ball.vel = core::polar(1.2, u(rng) / 5.0);
        const auto table = h.view(0).intercepts();
        const int mine = table.selfCycles(), other = table.teammateCycles();
        if (std::abs(mine - other) < 3) continue;  // too close to call
        ++races;
        int first = -1;
        for (int c = 0; c < 60 && first < 0; ++c) {
            for (size_t i = 0; i < 2 && first < 0; ++i)
                if (h.view(i).ballKickable()) first = static_cast<int>(i);
            for (size_t i = 0; i < 2; ++i)
                if (auto cmd = skills::interceptCommand(h.view(i))) h.command(*cmd, i);
            h.step();
        }
        if (first == (mine < other ? 0 : 1)) ++agree;
    }
    ASSERT_GE(races, 10);
    EXPECT_GE(agree, races - 1);
}

// A faster type (the table uses each player's own type) gets there sooner.
TEST(SkillsIntercept, TableUsesEachPlayersType) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(-20.0, 0.0), 0.0);
    h.addPlayer(Vec2(20.0, 0.0), core::kPi, true);
    h.ball.pos = Vec2(0.0, 0.0);
    std::vector<core::PlayerType> types(2, h.type);
    types[1].player_speed_max = 1.3;
    types[1].dash_power_rate *= 1.4;
    skills::WorldView w = h.view();
    w.player_types = &types;
    const int same = w.intercepts().opponentCycles();
    w.opponents[0].type_id = 1;
    w.intercept_cache.reset();
    EXPECT_EQ(same, w.intercepts().selfCycles());
    EXPECT_LT(w.intercepts().opponentCycles(), same);
}

// An opponent not seen for a while may be nearer: with a reach growing by age he gets
// there sooner, by the 10 cycles' worth at most; a fresh one and our players do not change.
TEST(SkillsIntercept, AnOldOpponentsReachGrowsWithHisAge) {
    PhysicsHarness h(false);
    h.addPlayer(Vec2(-20.0, 0.0), 0.0);
    h.addPlayer(Vec2(20.0, 0.0), core::kPi, true);
    h.ball.pos = Vec2(0.0, 0.0);
    skills::WorldView w = h.view();
    const int fresh = w.intercepts().opponentCycles();
    const int self = w.intercepts().selfCycles();
    w.opponent_reach_per_age_m = 0.5;
    w.intercept_cache.reset();
    EXPECT_EQ(w.intercepts().opponentCycles(), fresh);  // seen this cycle
    w.opponents[0].age_cycles = 10;
    w.intercept_cache.reset();
    const int old = w.intercepts().opponentCycles();
    EXPECT_LT(old, fresh - 3);  // 5 m nearer at about 1 m a cycle
    EXPECT_EQ(w.intercepts().selfCycles(), self);
    w.opponents[0].age_cycles = 40;
    w.intercept_cache.reset();
    EXPECT_EQ(w.intercepts().opponentCycles(), old);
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
