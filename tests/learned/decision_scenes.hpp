// Scenes and hand-worked values shared by the learned-decision tests: the thesis's candidate
// sets, a decision that favours one activity, playing a decision at a time, and the pass,
// shot and dribble scenes with their memberships.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "agent/learned/learned_decision.hpp"
#include "learning/vector_file.hpp"
#include "tests/learned/scene.hpp"

namespace fuzzball::agent::learned::scenes {

using core::Vec2;
using test::labels3;
using test::muOf;
using test::Scene;

// The thesis's candidate sets (no intercept filter): the scenes below are about values and
// updates, and keep the same candidates whatever the filter would say.
inline LearningConfig thesisConfig(const char* algorithm = "phc") {
    LearningConfig c;
    c.algorithm = algorithm;
    c.pass.safe_margin_cycles = c.dribble.safe_margin_cycles = c.shoot.safe_margin_cycles = kNoMarginCheck;
    c.dribble.max_goal_angle_deg = 180.0;
    c.pass.through_passes = false;  // passes to the teammate: the thesis's set, states worked by hand
    return c;
}
inline LearningConfig qConfig() { return thesisConfig("q"); }

inline std::unique_ptr<LearnedDecision> make(const LearningConfig& c) {
    auto d = LearnedDecision::create(c, 7);
    EXPECT_TRUE(d) << (d ? "" : d.error().message);
    return std::move(*d);
}

// A decision whose vectors make `activity` the choice: the other activities' q are lowered so
// that their Q(s,a) = -50 everywhere, while `activity` keeps its fresh vectors (so the update
// tests can work from fresh values). The vectors go through a file, as in a game.
inline std::unique_ptr<LearnedDecision> favouring(Activity activity, LearningConfig c, const test::TempDir& dir) {
    c.vectors_dir = dir.str();
    learning::AgentVectors v = make(c)->vectors();
    for (auto& [name, av] : v.activities)
        if (name != activityName(activity))
            for (double& q : av.q) q = -50.0 / (av.variables == 3 ? 9.0 : 3.0);
    learning::saveVectors(dir.file("player_07.yaml"), v);
    return make(c);
}

// Decides and executes at time t; the kick is sent in the same cycle.
inline BallDecision play(LearnedDecision& d, Scene& s, int t) {
    s.time(t);
    d.observe(s.ctx());
    const BallDecision b = d.decide(s.ctx());
    d.executed(b, s.ctx());
    s.events.last_kick_time = t;
    return b;
}

// Pass scene: teammate 2 ten metres ahead with one opponent in the cone, teammate 3 twenty
// metres square; far from the goal (no shot).
inline void passScene(Scene& s) {
    s.at(Vec2(10, 5));
    s.opponent(Vec2(15, 6.5));
    s.teammate(2, Vec2(20, 5));
    s.teammate(3, Vec2(10, 25));
}
// Memberships of teammate 2's state (1 opponent, 10 m, +10 m) or 3's (0, 20 m, 0 m). Fresh
// vectors value both the same (up to rounding), so the tests accept either choice.
inline std::vector<double> muPassTo(int unum) {
    if (unum == 2) return muOf({labels3(1, 0, 2), labels3(10, 5, 35), labels3(10, -20, 20)});
    return muOf({labels3(0, 0, 2), labels3(20, 5, 35), labels3(0, -20, 20)});
}

// Fresh q(k): initial_return 20 over the membership mass 3^(N-1) (27 states: N = 3).
inline double freshQ(std::size_t states) { return states == 27 ? 20.0 / 9.0 : 20.0 / 3.0; }

// q after one Q-learning step from fresh vectors.
inline std::vector<double> qAfter(const std::vector<double>& mu, double reward, double max_next) {
    std::vector<double> q(mu.size(), freshQ(mu.size()));
    const double Q = test::dot(q, mu);
    const double delta = reward + 0.3 * max_next - Q;
    for (size_t k = 0; k < q.size(); ++k) q[k] += 0.1 * delta * mu[k];
    return q;
}

inline void expectVector(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << "k = " << k;
}

// Shot scene: nobody to pass to, 15 m in front of the goal. The shot is forced in the tests
// below by lowering the other activities' values (favouring); the 7 points tie up to
// rounding; the chosen point's state, from features_test: opponents
// in the cone 0 (y = 0, +-6) or 1 (y = +-2, +-4), |y - 3| to the goalie, sqrt(15^2 + y^2).
inline void shotScene(Scene& s) {
    s.at(Vec2(40, 0));
    s.opponent(Vec2(52, 3), true);
    s.opponent(Vec2(47, -1));
}
inline std::vector<double> muShot(int y) {
    const double opp = (y == 0 || y == 6 || y == -6) ? 0.0 : 1.0;
    return muOf({labels3(opp, 0, 2), labels3(std::abs(y - 3.0), 0, 8),
                 labels3(std::sqrt(225.0 + y * y), 5, 35)});
}

// Dribble scene: alone at (10, 5); fresh Q ties at 20 over the 8 directions (up to
// rounding). Direction i is -90 + 45 i degrees; the goal path is at atan2(-5, 42.5).
inline void dribbleScene(Scene& s) { s.at(Vec2(10, 5)); }
inline double angleToGoalDeg(int i) {
    double d = std::abs(-90.0 + 45.0 * i - std::atan2(-5.0, 42.5) * 180.0 / M_PI);
    return d > 180.0 ? 360.0 - d : d;
}
inline std::vector<double> muDribble(int i, double opponents = 0.0) {
    return muOf({labels3(opponents, 0, 2), labels3(angleToGoalDeg(i), 0, 180)});
}

}  // namespace fuzzball::agent::learned::scenes
