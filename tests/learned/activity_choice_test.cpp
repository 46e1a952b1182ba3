// How the learned decision compares pass, dribble and shoot: on one scale (no built-in
// preference), by what it learned in the state at hand only, and the if-else clears it keeps.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "tests/learned/decision_scenes.hpp"

namespace fuzzball::agent::learned {
namespace {

using namespace scenes;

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

}  // namespace
}  // namespace fuzzball::agent::learned
