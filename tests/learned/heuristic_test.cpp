// The learned decision with a heuristic bonus: fresh vectors play the if-else decision's kick,
// a kick with no candidate near it is learned with its own state, and a learned value above
// the bonus overrides it. Expected values worked by hand, as in decision_test.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "agent/baseline_decision.hpp"
#include "tests/learned/decision_scenes.hpp"

namespace fuzzball::agent::learned {
namespace {

using namespace scenes;

// With a heuristic bonus, fresh vectors (every Q level) play what the if-else decision plays,
// learned as the candidate with its receiver, the nearest goal point or the dribble direction
// within 22.5 degrees.
// The kick is the if-else decision's own: its target and speed.
void expectSameChoice(const BallDecision& b, const BallDecision& h, const Vec2& me, const char* scene) {
    ASSERT_EQ(b.activity, h.activity) << scene;
    EXPECT_NEAR((b.target - h.target).norm(), 0.0, 1e-9) << scene;
    EXPECT_EQ(b.end_speed, h.end_speed) << scene;
    if (h.activity == Activity::Pass) {
        EXPECT_EQ(b.candidate, h.candidate) << scene;
    } else if (h.activity == Activity::Shoot) {
        EXPECT_LE(std::abs(b.target.y() - h.target.y()), 1.0) << scene;
    } else {
        const double gap = core::normalizeAngle(core::angleOf(b.target - me) - core::angleOf(h.target - me));
        EXPECT_LE(std::abs(gap), core::deg2rad(22.5) + 1e-9) << scene;
    }
}

TEST(LearnedDecision, HeuristicBonusStartsFromTheIfElseChoice) {
    LearningConfig c;
    c.heuristic_bonus = 10.0;
    const std::pair<const char*, void (*)(Scene&)> scenes[] = {
        {"pass", passScene}, {"dribble", dribbleScene},
        {"shot", [](Scene& s) {
             s.at(Vec2(38, -3));
             s.opponent(Vec2(52, 3), true);
         }},
        {"forward pass", [](Scene& s) {
             s.at(Vec2(-10, 0));
             s.teammate(9, Vec2(8, 3));
             s.teammate(4, Vec2(-18, -10));
         }}};
    std::set<Activity> played;
    for (const auto& [name, build] : scenes) {
        Scene s;
        build(s);
        auto d = make(c);
        const BallDecision h = BaselineDecision(c.team).decide(s.ctx());
        played.insert(h.activity);
        const BallDecision b = play(*d, s, 100);
        expectSameChoice(b, h, s.view.self.pos, name);
        EXPECT_NEAR(b.value, 20.0, 1e-9) << name;  // the value recorded is Q, not Q + bonus
    }
    EXPECT_EQ(played, (std::set<Activity>{Activity::Pass, Activity::Dribble, Activity::Shoot}));
}

// When no candidate is near the if-else kick (here the filter leaves no dribble direction),
// the kick joins the candidates with its own state, and its outcome is learned.
TEST(LearnedDecision, HeuristicKickWithNoCandidateNearItIsLearnedWithItsOwnState) {
    Scene s;
    dribbleScene(s);
    LearningConfig c = qConfig();
    c.heuristic_bonus = 10.0;
    c.dribble.max_goal_angle_deg = 1.0;  // the 8 fixed directions are all > 6 degrees off
    auto d = make(c);
    const BallDecision h = BaselineDecision(c.team).decide(s.ctx());
    ASSERT_EQ(h.activity, Activity::Dribble);
    const BallDecision b = play(*d, s, 300);
    expectSameChoice(b, h, s.view.self.pos, "dribble");
    s.time(303);
    s.owner(BallOwner::Opponent, 9);
    d->observe(s.ctx());
    ASSERT_TRUE(d->lastRecord());
    EXPECT_EQ(d->lastRecord()->candidate, 2);  // learned as the nearest direction, 0 degrees
    const Vec2 me = s.view.self.pos;
    const double angle = std::abs(core::rad2deg(core::normalizeAngle(
        core::angleOf(h.target - me) - core::angleOf(skills::WorldView::theirGoal() - me))));
    expectVector(d->learner(Activity::Dribble).vectors().q,
                 qAfter(muOf({labels3(0, 0, 2), labels3(angle, 0, 180)}), -30.0, 0.0));
}

// The bonus is a head start, not a rule: a candidate whose learned Q is more than the bonus
// above the if-else choice's is played instead.
TEST(LearnedDecision, ALearnedValueAboveTheBonusOverridesTheHeuristic) {
    for (const double bonus : {10.0, 80.0}) {
        Scene s;
        passScene(s);
        LearningConfig c = thesisConfig();
        c.heuristic_bonus = bonus;
        const BallDecision h = BaselineDecision(c.team).decide(s.ctx());
        ASSERT_TRUE(h.activity == Activity::Pass || h.activity == Activity::Dribble);
        const Activity other = h.activity == Activity::Pass ? Activity::Dribble : Activity::Pass;
        test::TempDir dir("decision");
        auto d = favouring(other, c, dir);  // the if-else choice's activity at Q = -50
        const BallDecision b = play(*d, s, 100);
        // 20 > -50 + 10, but 20 < -50 + 80.
        EXPECT_EQ(b.activity, bonus < 70.0 ? other : h.activity) << "bonus " << bonus;
        s.time(103);
        s.owner(BallOwner::Opponent, 9);
        d->observe(s.ctx());
        ASSERT_TRUE(d->lastRecord() && d->lastRecord()->heuristic);
        EXPECT_EQ(*d->lastRecord()->heuristic, bonus > 70.0) << "the record says whose choice it was";
    }
}

}  // namespace
}  // namespace fuzzball::agent::learned
