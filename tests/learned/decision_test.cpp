// The learned decision on scripted situations: what it chooses with fresh vectors, and for
// each outcome type the reward and the update. Q-learning updates are computed by hand here
// (q(k) += alpha (r + gamma maxQ' - Q(s,a)) mu_k(s,a), eqs. 2.4-2.6, with memberships worked
// out independently); the PHC update is compared with the learning library's own learner
// fed the same candidates.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/learned/learned_decision.hpp"
#include "learning/learner_factory.hpp"
#include "tests/learned/scene.hpp"

namespace fuzzball::agent::learned {
namespace {

using test::labels3;
using test::muOf;
using test::Scene;
using core::Vec2;

LearningConfig qConfig() {
    LearningConfig c;
    c.algorithm = "q";
    return c;
}

std::unique_ptr<LearnedDecision> make(const LearningConfig& c) {
    auto d = LearnedDecision::create(c, 7);
    EXPECT_TRUE(d) << (d ? "" : d.error().message);
    return std::move(*d);
}

// Decides and executes at time t; the kick is sent in the same cycle.
BallDecision play(LearnedDecision& d, Scene& s, int t) {
    s.time(t);
    d.observe(s.ctx());
    const BallDecision b = d.decide(s.ctx());
    d.executed(b, s.ctx());
    s.events.last_kick_time = t;
    return b;
}

// Pass scene: teammate 2 ten metres ahead with one opponent in the cone, teammate 3 twenty
// metres square; far from the goal (no shot).
void passScene(Scene& s) {
    s.at(Vec2(10, 5));
    s.opponent(Vec2(15, 6.5));
    s.teammate(2, Vec2(20, 5));
    s.teammate(3, Vec2(10, 25));
}
// Memberships of teammate 2's state (1 opponent, 10 m, +10 m) or 3's (0, 20 m, 0 m). Fresh
// vectors value both the same (up to rounding), so the tests accept either choice.
std::vector<double> muPassTo(int unum) {
    if (unum == 2) return muOf({labels3(1, 0, 2), labels3(10, 5, 35), labels3(10, -20, 20)});
    return muOf({labels3(0, 0, 2), labels3(20, 5, 35), labels3(0, -20, 20)});
}

// q after one Q-learning step from q = 20 everywhere.
std::vector<double> qAfter(const std::vector<double>& mu, double reward, double max_next) {
    std::vector<double> q(mu.size(), 20.0);
    const double Q = test::dot(q, mu);
    const double delta = reward + 0.3 * max_next - Q;
    for (size_t k = 0; k < q.size(); ++k) q[k] += 0.1 * delta * mu[k];
    return q;
}

void expectVector(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << "k = " << k;
}

TEST(LearnedDecision, FreshQVectorsPreferPassThenFirstReceiver) {
    Scene s;
    passScene(s);
    auto d = make(qConfig());
    const BallDecision b = play(*d, s, 100);
    // Fresh q = 20: Q(s,a) = 20 * sum_k mu_k = 20 * 3^(N-1): pass 180, dribble 60.
    EXPECT_EQ(b.activity, Activity::Pass);
    EXPECT_TRUE(b.candidate == 2 || b.candidate == 3) << b.candidate;
    EXPECT_NEAR(b.value, 180.0, 1e-9);
    EXPECT_EQ(b.target, b.candidate == 2 ? Vec2(20, 5) : Vec2(10, 25));
    EXPECT_TRUE(d->pending());
}

TEST(LearnedDecision, CompletedForwardPassRewardAndUpdate) {
    Scene s;
    passScene(s);
    auto d = make(qConfig());
    const int to = play(*d, s, 100).candidate;
    s.time(105);
    s.view.ball.pos = Vec2(21, 5);  // a teammate controls it 11 m ahead of the kick
    s.owner(BallOwner::Teammate, 2);
    d->observe(s.ctx());
    ASSERT_TRUE(d->lastRecord());
    const PossessionRecord& r = *d->lastRecord();
    EXPECT_EQ(r.outcome, Outcome::Teammate);
    EXPECT_EQ(r.cycle, 100);
    const double reward = 5.0 + 15.0 * 11.0 / 20.0;  // 13.25
    EXPECT_NEAR(*r.reward, reward, 1e-12);
    expectVector(d->learner(Activity::Pass).vectors().q, qAfter(muPassTo(to), reward, 0.0));
    EXPECT_NEAR(d->learner(Activity::Pass).vectors().totalReward, reward, 1e-12);
    EXPECT_EQ(d->learner(Activity::Pass).vectors().updates, 1);
    EXPECT_EQ(d->learner(Activity::Dribble).vectors().updates, 0);
    EXPECT_FALSE(d->pending());
}

TEST(LearnedDecision, CompletedBackwardPassReward) {
    Scene s;
    passScene(s);
    auto d = make(qConfig());
    const int to = play(*d, s, 100).candidate;
    s.time(104);
    s.view.ball.pos = Vec2(-5, 5);  // received 15 m behind: 5 - 20 * 15/20 = -10
    s.owner(BallOwner::Teammate, 2);
    d->observe(s.ctx());
    EXPECT_NEAR(*d->lastRecord()->reward, -10.0, 1e-12);
    expectVector(d->learner(Activity::Pass).vectors().q, qAfter(muPassTo(to), -10.0, 0.0));
    s.view.ball.pos = Vec2(-40, 5);
    EXPECT_DOUBLE_EQ(passReward(-50.0, RewardConfig{}), -15.0);  // saturates at 20 m back
    EXPECT_DOUBLE_EQ(passReward(35.0, RewardConfig{}), 20.0);
}

TEST(LearnedDecision, InterceptedPass) {
    Scene s;
    passScene(s);
    auto d = make(qConfig());
    const int to = play(*d, s, 100).candidate;
    s.time(101);
    d->observe(s.ctx());  // nothing yet
    EXPECT_TRUE(d->pending());
    s.time(103);
    s.owner(BallOwner::Opponent, 4);
    d->observe(s.ctx());
    EXPECT_EQ(d->lastRecord()->outcome, Outcome::Opponent);
    EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, -30.0);
    expectVector(d->learner(Activity::Pass).vectors().q, qAfter(muPassTo(to), -30.0, 0.0));
}

// Shot scene: nobody to pass to, 15 m in front of the goal; fresh Q: shoot 180 > dribble 60.
// The 7 points tie up to rounding; the chosen point's state, from features_test: opponents
// in the cone 0 (y = 0, +-6) or 1 (y = +-2, +-4), |y - 3| to the goalie, sqrt(15^2 + y^2).
void shotScene(Scene& s) {
    s.at(Vec2(40, 0));
    s.opponent(Vec2(52, 3), true);
    s.opponent(Vec2(47, -1));
}
std::vector<double> muShot(int y) {
    const double opp = (y == 0 || y == 6 || y == -6) ? 0.0 : 1.0;
    return muOf({labels3(opp, 0, 2), labels3(std::abs(y - 3.0), 0, 8),
                 labels3(std::sqrt(225.0 + y * y), 5, 35)});
}

TEST(LearnedDecision, GoalFromAShot) {
    Scene s;
    shotScene(s);
    auto d = make(qConfig());
    const BallDecision b = play(*d, s, 200);
    ASSERT_EQ(b.activity, Activity::Shoot);
    EXPECT_EQ(b.target, Vec2(55, b.candidate));
    s.time(206);
    s.events.our_score = 1;
    s.mode(core::PlayMode::AfterGoal_L);
    d->observe(s.ctx());
    EXPECT_EQ(d->lastRecord()->outcome, Outcome::GoalFor);
    EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, 75.0);
    expectVector(d->learner(Activity::Shoot).vectors().q, qAfter(muShot(b.candidate), 75.0, 0.0));
}

TEST(LearnedDecision, ShotCaughtOrOutIsLost) {
    for (auto mode : {core::PlayMode::FreeKick_R /* their goalie's catch */, core::PlayMode::GoalKick_R}) {
        Scene s;
        shotScene(s);
        auto d = make(qConfig());
        const int y = play(*d, s, 200).candidate;
        s.time(207);
        s.mode(mode);
        d->observe(s.ctx());
        EXPECT_EQ(d->lastRecord()->outcome, Outcome::SetPlayTheirs);
        EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, -30.0);
        expectVector(d->learner(Activity::Shoot).vectors().q, qAfter(muShot(y), -30.0, 0.0));
    }
}

TEST(LearnedDecision, ShotToOurCornerKickEarnsNothing) {
    Scene s;
    shotScene(s);
    auto d = make(qConfig());
    const int y = play(*d, s, 200).candidate;
    s.time(207);
    s.mode(core::PlayMode::CornerKick_L);
    d->observe(s.ctx());
    EXPECT_EQ(d->lastRecord()->outcome, Outcome::SetPlayOurs);
    EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, 0.0);
    expectVector(d->learner(Activity::Shoot).vectors().q, qAfter(muShot(y), 0.0, 0.0));
}

// Dribble scene: alone at (10, 5); fresh Q ties at 60 over the 8 directions (up to
// rounding). Direction i is -90 + 45 i degrees; the goal path is at atan2(-5, 42.5).
void dribbleScene(Scene& s) { s.at(Vec2(10, 5)); }
double angleToGoalDeg(int i) {
    double d = std::abs(-90.0 + 45.0 * i - std::atan2(-5.0, 42.5) * 180.0 / M_PI);
    return d > 180.0 ? 360.0 - d : d;
}
std::vector<double> muDribble(int i, double opponents = 0.0) {
    return muOf({labels3(opponents, 0, 2), labels3(angleToGoalDeg(i), 0, 180)});
}

TEST(LearnedDecision, DribbleKeptContinuesIntoTheNextDecision) {
    Scene s;
    dribbleScene(s);
    auto d = make(qConfig());
    const BallDecision b = play(*d, s, 300);
    ASSERT_EQ(b.activity, Activity::Dribble);
    // Four cycles later the ball is kickable again: the next decision resolves it as "self".
    s.time(304);
    d->observe(s.ctx());
    EXPECT_TRUE(d->pending());
    d->decide(s.ctx());
    const PossessionRecord r = *d->lastRecord();
    EXPECT_EQ(r.outcome, Outcome::Self);
    const double reward = 4.5 * std::cos(angleToGoalDeg(b.candidate) * M_PI / 180.0);
    EXPECT_NEAR(*r.reward, reward, 1e-12);
    // Not terminal: max_a' Q(s',a') over the next decision (the same state, fresh vectors):
    // the dribble's 60 (no pass, no shot from here).
    expectVector(d->learner(Activity::Dribble).vectors().q, qAfter(muDribble(b.candidate), reward, 60.0));
}

TEST(LearnedDecision, DribbleTurnWithoutKickIsTheSamePossession) {
    Scene s;
    dribbleScene(s);
    auto d = make(qConfig());
    s.time(300);
    d->observe(s.ctx());
    BallDecision b = d->decide(s.ctx());
    d->executed(b, s.ctx());  // a turn: no kick sent (last_kick_time stays -1)
    s.time(301);
    d->observe(s.ctx());
    const int first = b.candidate;
    b = d->decide(s.ctx());
    d->executed(b, s.ctx());
    EXPECT_EQ(b.candidate, first);
    EXPECT_FALSE(d->lastRecord());  // nothing resolved
    EXPECT_EQ(d->learner(Activity::Dribble).vectors().updates, 0);
}

TEST(LearnedDecision, DribbleLostAndOutOfBounds) {
    {
        Scene s;
        dribbleScene(s);
        auto d = make(qConfig());
        const int i = play(*d, s, 300).candidate;
        s.time(303);
        s.owner(BallOwner::Opponent, 9);
        d->observe(s.ctx());
        EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, -30.0);
        expectVector(d->learner(Activity::Dribble).vectors().q, qAfter(muDribble(i), -30.0, 0.0));
    }
    {
        Scene s;
        dribbleScene(s);
        auto d = make(qConfig());
        play(*d, s, 300);
        s.time(303);
        s.mode(core::PlayMode::KickIn_R);
        d->observe(s.ctx());
        EXPECT_EQ(d->lastRecord()->outcome, Outcome::SetPlayTheirs);
        EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, -30.0);
    }
}

TEST(LearnedDecision, TimeoutAndUnresolved) {
    {
        Scene s;
        dribbleScene(s);
        auto d = make(qConfig());
        const int i = play(*d, s, 300).candidate;
        s.time(349);
        d->observe(s.ctx());
        EXPECT_TRUE(d->pending());  // 49 < 50 cycles
        s.time(350);
        d->observe(s.ctx());
        EXPECT_EQ(d->lastRecord()->outcome, Outcome::Timeout);
        EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, 0.0);
        expectVector(d->learner(Activity::Dribble).vectors().q, qAfter(muDribble(i), 0.0, 0.0));
    }
    {
        Scene s;
        dribbleScene(s);
        auto d = make(qConfig());
        play(*d, s, 300);
        s.time(303);
        s.mode(core::PlayMode::TimeOver);
        d->observe(s.ctx());
        EXPECT_EQ(d->lastRecord()->outcome, Outcome::Unresolved);
        EXPECT_FALSE(d->lastRecord()->reward);
        EXPECT_EQ(d->learner(Activity::Dribble).vectors().updates, 0);
        EXPECT_DOUBLE_EQ(d->learner(Activity::Dribble).vectors().q[0], 20.0);
    }
}

TEST(LearnedDecision, GoalAgainstWhilePendingIsLost) {
    Scene s;
    passScene(s);
    auto d = make(qConfig());
    play(*d, s, 100);
    s.time(120);
    s.events.their_score = 1;
    d->observe(s.ctx());
    EXPECT_EQ(d->lastRecord()->outcome, Outcome::GoalAgainst);
    EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, -30.0);
}

TEST(LearnedDecision, LearningOffKeepsVectorsButRecords) {
    Scene s;
    passScene(s);
    LearningConfig c = qConfig();
    c.learning = false;
    auto d = make(c);
    play(*d, s, 100);
    s.time(104);
    s.owner(BallOwner::Opponent, 3);
    d->observe(s.ctx());
    EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, -30.0);
    EXPECT_EQ(d->learner(Activity::Pass).vectors().updates, 0);
    EXPECT_EQ(d->learner(Activity::Pass).vectors().q, std::vector<double>(27, 20.0));
}

TEST(LearnedDecision, PhcUpdateMatchesTheLibraryLearner) {
    Scene s;
    passScene(s);
    LearningConfig c;  // phc
    auto d = make(c);
    const BallDecision b = play(*d, s, 100);
    // PHC's initial Pi(s,a) = 20 / |A| for every candidate: pass 2.0, dribble 2.5, so a
    // dribble wins.
    ASSERT_EQ(b.activity, Activity::Dribble);
    EXPECT_NEAR(b.value, 20.0 / 8.0, 1e-12);
    // The reference: the library's PHC learner with the same 8 candidates.
    const learning::FuzzyStateSpace& space = d->space(Activity::Dribble);
    auto ref = learning::makeLearner("phc", 3, 2, 8, learning::LearnerParams{});
    learning::CandidateSet set(space.size(), 8);
    const double to_goal = std::atan2(-5.0, 42.5) * 180.0 / M_PI;
    for (int i = 0; i < 8; ++i) {
        double diff = std::abs(-90.0 + 45.0 * i - to_goal);
        if (diff > 180) diff = 360 - diff;
        const double opp = (i == 2) ? 1.0 : 0.0;  // the opponent at (15, 6.5) is ahead
        const double crisp[2] = {opp, diff};
        space.fill(set, static_cast<size_t>(i), crisp);
    }
    s.time(103);
    s.owner(BallOwner::Opponent, 5);
    d->observe(s.ctx());
    ref->update(set, static_cast<size_t>(b.candidate), -30.0, 0.0);
    expectVector(d->learner(Activity::Dribble).vectors().q, ref->vectors().q);
    expectVector(d->learner(Activity::Dribble).vectors().pi, ref->vectors().pi);
}

}  // namespace
}  // namespace fuzzball::agent::learned
