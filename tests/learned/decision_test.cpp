// The learned decision on scripted situations: how it compares the activities, and for each
// outcome type the reward and the update. Expected values are worked out here from the
// thesis's equations (Q: eqs. 2.4-2.6; PHC: 3.1-3.6) with memberships computed by hand, never
// by calling the learning library.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "agent/baseline_decision.hpp"
#include "agent/learned/learned_decision.hpp"
#include "learning/vector_file.hpp"
#include "tests/learned/scene.hpp"

namespace fuzzball::agent::learned {
namespace {

using test::labels3;
using test::muOf;
using test::Scene;
using core::Vec2;

// The thesis's candidate sets (no intercept filter): the scenes below are about values and
// updates, and keep the same candidates whatever the filter would say.
LearningConfig thesisConfig(const char* algorithm = "phc") {
    LearningConfig c;
    c.algorithm = algorithm;
    c.pass.safe_margin_cycles = c.dribble.safe_margin_cycles = c.shoot.safe_margin_cycles = kNoMarginCheck;
    c.dribble.max_goal_angle_deg = 180.0;
    c.pass.through_passes = false;  // passes to the teammate: the thesis's set, states worked by hand
    return c;
}
LearningConfig qConfig() { return thesisConfig("q"); }

std::unique_ptr<LearnedDecision> make(const LearningConfig& c) {
    auto d = LearnedDecision::create(c, 7);
    EXPECT_TRUE(d) << (d ? "" : d.error().message);
    return std::move(*d);
}

// A decision whose vectors make `activity` the choice: the other activities' q are lowered so
// that their Q(s,a) = -50 everywhere, while `activity` keeps its fresh vectors (so the update
// tests can work from fresh values). The vectors go through a file, as in a game.
std::unique_ptr<LearnedDecision> favouring(Activity activity, LearningConfig c, const test::TempDir& dir) {
    c.vectors_dir = dir.str();
    learning::AgentVectors v = make(c)->vectors();
    for (auto& [name, av] : v.activities)
        if (name != activityName(activity))
            for (double& q : av.q) q = -50.0 / (av.variables == 3 ? 9.0 : 3.0);
    learning::saveVectors(dir.file("player_07.yaml"), v);
    return make(c);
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

// Fresh q(k): initial_return 20 over the membership mass 3^(N-1) (27 states: N = 3).
double freshQ(std::size_t states) { return states == 27 ? 20.0 / 9.0 : 20.0 / 3.0; }

// q after one Q-learning step from fresh vectors.
std::vector<double> qAfter(const std::vector<double>& mu, double reward, double max_next) {
    std::vector<double> q(mu.size(), freshQ(mu.size()));
    const double Q = test::dot(q, mu);
    const double delta = reward + 0.3 * max_next - Q;
    for (size_t k = 0; k < q.size(); ++k) q[k] += 0.1 * delta * mu[k];
    return q;
}

void expectVector(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << "k = " << k;
}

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

// Shot scene: nobody to pass to, 15 m in front of the goal. The shot is forced in the tests
// below by lowering the other activities' values (favouring); the 7 points tie up to
// rounding; the chosen point's state, from features_test: opponents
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

// Dribble scene: alone at (10, 5); fresh Q ties at 20 over the 8 directions (up to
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

// With field_position the dribble state has the ball's x as a third variable: a loss in our
// third updates only the states of our third, and Q still starts at the initial return.
TEST(LearnedDecision, FieldPositionKeepsWhatADribbleLearnsToItsPartOfThePitch) {
    LearningConfig c = qConfig();
    c.dribble.field_position = true;
    Scene s;
    s.at(Vec2(-35, 5));
    auto d = make(c);
    const BallDecision b = play(*d, s, 300);
    ASSERT_EQ(b.activity, Activity::Dribble);
    EXPECT_NEAR(b.value, 20.0, 1e-9);
    ASSERT_EQ(d->learner(Activity::Dribble).vectors().q.size(), 27u);
    s.time(303);
    s.owner(BallOwner::Opponent, 9);
    d->observe(s.ctx());
    double angle = std::abs(-90.0 + 45.0 * b.candidate - std::atan2(-5.0, 87.5) * 180.0 / M_PI);
    if (angle > 180.0) angle = 360.0 - angle;
    const std::vector<double> mu = muOf({labels3(0, 0, 2), labels3(angle, 0, 180), labels3(-35, -35, 35)});
    expectVector(d->learner(Activity::Dribble).vectors().q, qAfter(mu, -30.0, 0.0));
}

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

// A scene with all three activities: 30 m from their goal (shots), a free teammate ahead
// (a pass), room to dribble.
void allActivitiesScene(Scene& s) {
    s.at(Vec2(25, 0));
    s.teammate(9, Vec2(38, 8));
}

TEST(LearnedDecision, NoBuiltInPreferenceBetweenActivities) {
    for (const char* algorithm : {"q", "phc"}) {
        std::map<Activity, int> count;
        const int n = 300;
        for (int seed = 1; seed <= n; ++seed) {
            Scene s;
            allActivitiesScene(s);
            LearningConfig c;
            c.algorithm = algorithm;
            c.seed = static_cast<unsigned>(seed);
            ++count[play(*make(c), s, 100).activity];
        }
        // Equal values: each activity about a third of the time (binomial sd 8 of 300).
        for (Activity a : {Activity::Pass, Activity::Dribble, Activity::Shoot})
            EXPECT_GT(count[a], 70) << algorithm << " " << activityName(a);
    }
}

// Pass to a free teammate 20 m ahead: fuzzy labels (opponents 0, distance medium, forward
// large), state k = 0 + 1 * 3 + 2 * 9 = 21, every membership 1 there.
void freeForwardPassScene(Scene& s) {
    s.at(Vec2(-20, 5));
    s.teammate(2, Vec2(0, 5));
}
// Pass 35 m back into two opponents: labels (2, 2, 0), sharing none with k = 21.
void crowdedBackPassScene(Scene& s) {
    s.at(Vec2(10, 5));
    s.opponent(Vec2(-10, 9));
    s.opponent(Vec2(-10, 1));
    s.teammate(2, Vec2(-25, 5));
}

std::unique_ptr<LearnedDecision> withPassState21(LearningConfig c, const test::TempDir& dir,
                                                 double raise) {
    c.vectors_dir = dir.str();
    learning::AgentVectors v = make(c)->vectors();
    v.activities.at("pass").q[21] += raise;
    learning::saveVectors(dir.file("player_07.yaml"), v);
    return make(c);
}

TEST(LearnedDecision, RaisingAPassStateMakesPassTheChoiceThereOnly) {
    for (const char* algorithm : {"q", "phc"}) {
        int passes_there = 0, passes_elsewhere = 0;
        const int n = 40;
        for (int seed = 1; seed <= n; ++seed) {
            test::TempDir dir("decision");
            LearningConfig c = thesisConfig(algorithm);
            c.seed = static_cast<unsigned>(seed);
            Scene there;
            freeForwardPassScene(there);
            const BallDecision b = play(*withPassState21(c, dir, 5.0), there, 100);
            passes_there += b.activity == Activity::Pass;
            if (b.activity == Activity::Pass) {
                EXPECT_NEAR(b.value, 25.0, 1e-9);
            }
            Scene elsewhere;
            crowdedBackPassScene(elsewhere);
            passes_elsewhere += play(*withPassState21(c, dir, 5.0), elsewhere, 100).activity == Activity::Pass;
        }
        EXPECT_EQ(passes_there, n) << algorithm;
        // Unchanged values there: pass wins only its share of the draw (1/2: pass or dribble;
        // binomial sd 3.2 of 40).
        EXPECT_GT(passes_elsewhere, 10) << algorithm;
        EXPECT_LT(passes_elsewhere, 30) << algorithm;
    }
}

// The thesis's PHC value Pi(s,a) would rise after a single-candidate pass that earned less
// than expected (the normalisation lifts its policy mass to 1); the expected return falls,
// so the same state now prefers the untried dribble.
TEST(LearnedDecision, ADisappointingPassIsNotChosenAgain) {
    test::TempDir dir("decision");
    Scene s;
    freeForwardPassScene(s);
    LearningConfig c;  // phc with the shipped filters
    c.pass.through_passes = false;  // the pass goes to the teammate, whose state is worked out
    auto d = withPassState21(c, dir, 1.0);  // pass Q = 21 here
    const BallDecision first = play(*d, s, 100);
    ASSERT_EQ(first.activity, Activity::Pass);
    s.time(110);
    s.view.ball.pos = Vec2(-20.0 + 20.0 / 3.0, 5);  // received 6.67 m ahead: reward +10
    s.owner(BallOwner::Teammate, 2);
    d->observe(s.ctx());
    EXPECT_NEAR(*d->lastRecord()->reward, 10.0, 1e-9);
    // Q += alpha (r - Q) sum_k mu_k^2, with sum_k mu_k^2 = 5 at the labels' centres.
    s.at(Vec2(-20, 5));
    s.owner(BallOwner::Self);
    const BallDecision second = play(*d, s, 120);
    EXPECT_EQ(second.activity, Activity::Dribble);
    EXPECT_NEAR(second.value, 20.0, 1e-9);
    const double q_pass = 21.0 + 0.1 * (10.0 - 21.0) * 5.0;  // 15.5
    const std::vector<double> mu = muOf({labels3(0, 0, 2), labels3(20, 5, 35), labels3(20, -20, 20)});
    EXPECT_NEAR(test::dot(d->learner(Activity::Pass).vectors().q, mu), q_pass, 1e-9);
}

// Pressed in our third (team.yaml: an opponent within 4 m, behind x = -17.5) with no safe
// pass, the player clears, as the if-else decision does, and no learned possession starts;
// with the opponent 10 m away it dribbles, a learned choice.
TEST(LearnedDecision, PressedInOurThirdWithNoSafePassClears) {
    for (double opponent_m : {2.5, 10.0}) {
        Scene s;
        s.at(Vec2(-30, 0));
        s.opponent(Vec2(-30, opponent_m));
        LearningConfig c = LearningConfig{};
        c.learning = false;
        auto d = make(c);
        const BallDecision b = play(*d, s, 100);
        if (opponent_m < 4.0) {
            EXPECT_EQ(b.activity, Activity::Clear);
            EXPECT_FALSE(d->pending());
        } else {
            EXPECT_EQ(b.activity, Activity::Dribble);
            EXPECT_TRUE(d->pending());
        }
    }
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
