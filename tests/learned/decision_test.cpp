// The learned decision on scripted situations: for each outcome type the reward and the
// update (the activity comparison and the heuristic have files of their own). Expected values are worked out here from the
// thesis's equations (Q: eqs. 2.4-2.6; PHC: 3.1-3.6) with memberships computed by hand, never
// by calling the learning library.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "agent/baseline_decision.hpp"
#include "agent/learned/learned_decision.hpp"
#include "learning/vector_file.hpp"
#include "tests/learned/decision_scenes.hpp"
#include "tests/learned/scene.hpp"

namespace fuzzball::agent::learned {
namespace {

using namespace scenes;

TEST(LearnedDecision, FreshVectorsValueEveryActivityAtTheInitialReturn) {
    for (const char* algorithm : {"q", "phc", "wolf", "pdwolf"}) {
        Scene s;
        passScene(s);
        LearningConfig c;
        c.algorithm = algorithm;
        auto d = make(c);
        const BallDecision b = play(*d, s, 100);
        // Q(s,a) = sum_k q(k) mu_k(s,a) = 20 whatever the activity's variable count.
        EXPECT_NEAR(b.value, 20.0, 1e-9) << algorithm;
        EXPECT_TRUE(d->pending());
    }
}

TEST(LearnedDecision, CompletedForwardPassRewardAndUpdate) {
    Scene s;
    passScene(s);
    test::TempDir dir("decision");
    auto d = favouring(Activity::Pass, qConfig(), dir);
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
    test::TempDir dir("decision");
    auto d = favouring(Activity::Pass, qConfig(), dir);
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
    test::TempDir dir("decision");
    auto d = favouring(Activity::Pass, qConfig(), dir);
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


TEST(LearnedDecision, GoalFromAShot) {
    Scene s;
    shotScene(s);
    test::TempDir dir("decision");
        auto d = favouring(Activity::Shoot, qConfig(), dir);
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
        test::TempDir dir("decision");
        auto d = favouring(Activity::Shoot, qConfig(), dir);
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
    test::TempDir dir("decision");
        auto d = favouring(Activity::Shoot, qConfig(), dir);
    const int y = play(*d, s, 200).candidate;
    s.time(207);
    s.mode(core::PlayMode::CornerKick_L);
    d->observe(s.ctx());
    EXPECT_EQ(d->lastRecord()->outcome, Outcome::SetPlayOurs);
    EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, 0.0);
    expectVector(d->learner(Activity::Shoot).vectors().q, qAfter(muShot(y), 0.0, 0.0));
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
    // 20, the initial return of every candidate.
    expectVector(d->learner(Activity::Dribble).vectors().q, qAfter(muDribble(b.candidate), reward, 20.0));
}

// The territory terms (off in the thesis's rewards): ground gained while the ball stays ours
// is added to the activity's reward, and a loss costs more the deeper in our half it is.
TEST(LearnedDecision, TerritoryRewardsGroundKeptAndLossesNearOurGoal) {
    LearningConfig c = qConfig();
    c.rewards.progress_per_m = 0.5;
    c.rewards.lost_depth_extra = -20.0;
    {
        Scene s;
        dribbleScene(s);
        auto d = make(c);
        const BallDecision b = play(*d, s, 300);
        s.time(304);
        s.at(Vec2(13, 5));  // the dribbler has the ball again 3 m further up
        d->observe(s.ctx());
        d->decide(s.ctx());
        const double reward = 4.5 * std::cos(angleToGoalDeg(b.candidate) * M_PI / 180.0) + 0.5 * 3.0;
        EXPECT_NEAR(*d->lastRecord()->reward, reward, 1e-9);
    }
    for (const auto& [loss_x, reward] : {std::pair{-26.25, -30.0 - 10.0}, std::pair{-52.5, -50.0},
                                         std::pair{5.0, -30.0}}) {
        Scene s;
        s.at(Vec2(loss_x + 2.0, 5));
        auto d = make(c);
        play(*d, s, 300);
        s.time(303);
        s.view.ball.pos = Vec2(loss_x, 5);
        s.owner(BallOwner::Opponent, 9);
        d->observe(s.ctx());
        ASSERT_TRUE(d->lastRecord());
        EXPECT_EQ(d->lastRecord()->outcome, Outcome::Opponent);
        EXPECT_NEAR(*d->lastRecord()->reward, reward, 1e-9) << "lost at x = " << loss_x;
    }
}

// A dribble from `at` (the scene's opponents placed) with a third dribble variable whose
// memberships at that moment are `third`; the dribble is lost 3 cycles later. Q starts at the
// initial return, and the loss updates the 27 states by the memberships of all three.
void expectALostDribbleUpdatesByThreeVariables(const LearningConfig& c, Scene& s, const Vec2& at,
                                               const std::array<double, 3>& third) {
    auto d = make(c);
    const BallDecision b = play(*d, s, 300);
    ASSERT_EQ(b.activity, Activity::Dribble);
    EXPECT_NEAR(b.value, 20.0, 1e-9);
    ASSERT_EQ(d->learner(Activity::Dribble).vectors().q.size(), 27u);
    s.time(303);
    s.owner(BallOwner::Opponent, 1);
    d->observe(s.ctx());
    const double to_goal = std::atan2(-at.y(), 52.5 - at.x()) * 180.0 / M_PI;
    double angle = std::abs(-90.0 + 45.0 * b.candidate - to_goal);
    if (angle > 180.0) angle = 360.0 - angle;
    const double dir = -90.0 + 45.0 * b.candidate;
    int cone = 0;  // opponents within 22.5 degrees of the direction, up to 10 m away
    for (const auto& o : s.view.opponents) {
        const Vec2 rel = o.pos - at;
        double off = std::abs(std::atan2(rel.y(), rel.x()) * 180.0 / M_PI - dir);
        if (off > 180.0) off = 360.0 - off;
        if (off <= 22.5 && rel.norm() <= 10.0) ++cone;
    }
    const std::vector<double> mu = muOf({labels3(cone, 0, 2), labels3(angle, 0, 180), third});
    expectVector(d->learner(Activity::Dribble).vectors().q, qAfter(mu, -30.0, 0.0));
}

// With field_position the dribble state has the ball's x as a third variable: a loss in our
// third updates only the states of our third, and Q still starts at the initial return.
TEST(LearnedDecision, FieldPositionKeepsWhatADribbleLearnsToItsPartOfThePitch) {
    LearningConfig c = qConfig();
    c.dribble.field_position = true;
    Scene s;
    s.at(Vec2(-35, 5));
    expectALostDribbleUpdatesByThreeVariables(c, s, Vec2(-35, 5), labels3(-35, -35, 35));
}

// With pressure the dribble state has the nearest opponent's distance to the ball as a third
// variable: a loss with an opponent 3 m away updates each state by memberships that weigh
// that distance (1 m label 0.5, 5 m label 0.5, 9 m label 0).
TEST(LearnedDecision, PressureKeepsWhatADribbleLearnsToHowNearTheOpponentIs) {
    LearningConfig c = qConfig();
    c.dribble.pressure = true;
    Scene s;
    s.at(Vec2(0, 5));
    s.opponent(Vec2(-3, 5));  // 3 m behind the dribbler
    expectALostDribbleUpdatesByThreeVariables(c, s, Vec2(0, 5), labels3(3, 1, 9));
}

TEST(LearnedDecision, AChoiceThatWasNotKickedStartsNoPossession) {
    Scene s;
    dribbleScene(s);
    auto d = make(qConfig());
    s.time(300);
    d->observe(s.ctx());
    d->decide(s.ctx());  // the skill turned or dashed: the brain does not call executed()
    EXPECT_FALSE(d->pending());
    s.time(301);
    d->observe(s.ctx());
    d->decide(s.ctx());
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
        EXPECT_DOUBLE_EQ(d->learner(Activity::Dribble).vectors().q[0], 20.0 / 3.0);
    }
}

TEST(LearnedDecision, GoalAgainstWhilePendingIsLost) {
    Scene s;
    passScene(s);
    test::TempDir dir("decision");
    auto d = favouring(Activity::Pass, qConfig(), dir);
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
    test::TempDir dir("decision");
    auto d = favouring(Activity::Pass, c, dir);
    play(*d, s, 100);
    s.time(104);
    s.owner(BallOwner::Opponent, 3);
    d->observe(s.ctx());
    EXPECT_DOUBLE_EQ(*d->lastRecord()->reward, -30.0);
    EXPECT_EQ(d->learner(Activity::Pass).vectors().updates, 0);
    EXPECT_EQ(d->learner(Activity::Pass).vectors().q, std::vector<double>(27, 20.0 / 9.0));
}

// One PHC step worked out by hand (eqs. 2.4-2.6 for q, then 3.6, 3.5, 3.4 and the linear
// normalisation 3.3 over the 8 dribble candidates, |A| = 8, K = 9).
TEST(LearnedDecision, PhcStepByHand) {
    Scene s;
    dribbleScene(s);
    auto d = make(thesisConfig());  // phc, all 8 directions
    const BallDecision b = play(*d, s, 100);
    ASSERT_EQ(b.activity, Activity::Dribble);
    const auto chosen = static_cast<std::size_t>(b.candidate);
    s.time(103);
    s.owner(BallOwner::Opponent, 5);
    d->observe(s.ctx());  // lost: -30, terminal

    const std::size_t K = 9, A = 8;
    std::vector<std::vector<double>> mu(A);
    for (std::size_t a = 0; a < A; ++a) mu[a] = muDribble(static_cast<int>(a));
    const std::vector<double> q = qAfter(mu[chosen], -30.0, 0.0);
    std::size_t greedy = 0;
    for (std::size_t a = 1; a < A; ++a)
        if (test::dot(q, mu[a]) > test::dot(q, mu[greedy])) greedy = a;
    std::vector<double> pi(K, 3.0 / (8.0 * 9.0));  // L / (|A| K), eq. 3.2
    std::vector<double> small(A);
    for (std::size_t a = 0; a < A; ++a) small[a] = std::min(test::dot(pi, mu[a]), 0.5 / (A - 1.0));
    double big = -small[chosen];
    if (chosen == greedy) {
        big = 0.0;
        for (std::size_t a = 0; a < A; ++a)
            if (a != chosen) big += small[a];
    }
    for (std::size_t k = 0; k < K; ++k) pi[k] = std::max(0.0, pi[k] + big / K * mu[chosen][k]);
    double total = 0.0;
    for (std::size_t a = 0; a < A; ++a) total += test::dot(pi, mu[a]);
    for (double& p : pi) p /= total;
    expectVector(d->learner(Activity::Dribble).vectors().q, q);
    expectVector(d->learner(Activity::Dribble).vectors().pi, pi);
    EXPECT_NE(chosen, greedy);  // the lost direction is no longer the greedy one
}


// PD-WoLF keeps its slopes per domain action: a pass to teammate u is action u - 2 whatever
// the order in which the teammates were seen.
TEST(LearnedDecision, PdWolfSlopesFollowTheReceiverNotTheListOrder) {
    for (bool reversed : {false, true}) {
        Scene s;
        s.at(Vec2(10, 5));
        s.opponent(Vec2(15, 6.5));
        if (reversed) s.teammate(3, Vec2(10, 25));
        s.teammate(2, Vec2(20, 5));
        if (!reversed) s.teammate(3, Vec2(10, 25));
        test::TempDir dir("decision");
        LearningConfig c = thesisConfig("pdwolf");
        auto d = favouring(Activity::Pass, c, dir);
        const BallDecision b = play(*d, s, 100);
        ASSERT_EQ(b.activity, Activity::Pass);
        s.time(103);
        s.owner(BallOwner::Opponent, 4);
        d->observe(s.ctx());
        const std::vector<double>& slope = d->learner(Activity::Pass).vectors().slope;
        ASSERT_EQ(slope.size(), 10u * 27u);
        for (std::size_t a = 0; a < 10; ++a) {
            double mass = 0.0;
            for (std::size_t k = 0; k < 27; ++k) mass += std::abs(slope[a * 27 + k]);
            if (a == static_cast<std::size_t>(b.candidate - 2)) EXPECT_GT(mass, 0.0) << a;
            else EXPECT_EQ(mass, 0.0) << a;
        }
    }
}

}  // namespace
}  // namespace fuzzball::agent::learned
