// Candidates and crisp state variables of pass / dribble / shoot on hand-built views; the
// expected values are worked out by hand from the geometry in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "agent/learned/ball_features.hpp"
#include "skills/body_kick.hpp"
#include "tests/learned/scene.hpp"

namespace fuzzball::agent::learned {
namespace {

using test::Scene;
using core::Vec2;

// Self and ball at (10, 5); one opponent at (15, 6.5) (16.7 deg off the x axis, 5.2 m away)
// and one at (5, 5.2) (on the line back toward (0, 5), 0.2 m off it).
void standard(Scene& s) {
    s.at(Vec2(10, 5));
    s.opponent(Vec2(15, 6.5));
    s.opponent(Vec2(5, 5.2));
}

TEST(LearnedFeatures, PassCandidatesAreVisibleFieldPlayersWithAClearLine) {
    Scene s;
    standard(s);
    s.teammate(2, Vec2(20, 5));              // 10 m ahead; opponent 1 inside the 45-degree cone
    s.teammate(3, Vec2(10, 25), 5);          // 20 m square; nobody in the cone
    s.teammate(4, Vec2(0, 5));               // line blocked by opponent 2 (0.2 m off it)
    s.teammate(5, Vec2(-40, 0), 0, true);    // the goalie
    s.teammate(1, Vec2(-45, 0));             // unum 1 is our goalie too
    s.teammate(6, Vec2(20, 15), 20);         // not seen for 20 cycles
    s.teammate(8, Vec2(11, 6));              // 1.4 m: too near
    s.teammate(9, Vec2(55, 5));              // 45 m: too far
    PassConfig c;
    c.safe_margin_cycles = kNoMarginCheck;  // the thesis's geometry alone
    c.through_passes = false;
    std::vector<Candidate> out;
    passCandidates(s.view, c, skills::OptionParams{}, out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].id, 2);
    EXPECT_DOUBLE_EQ(out[0].crisp[0], 1.0);
    EXPECT_DOUBLE_EQ(out[0].crisp[1], 10.0);
    EXPECT_DOUBLE_EQ(out[0].crisp[2], 10.0);
    EXPECT_EQ(out[1].id, 3);
    EXPECT_DOUBLE_EQ(out[1].crisp[0], 0.0);
    EXPECT_DOUBLE_EQ(out[1].crisp[1], 20.0);
    EXPECT_DOUBLE_EQ(out[1].crisp[2], 0.0);
    EXPECT_EQ(out[0].target, Vec2(20, 5));
}

// The team's pass evaluator: with nobody near, the through pass 6 m ahead of the receiver
// (team default through_lead_m) gains more ground than the pass to him and is the candidate,
// arriving at the through speed; a receiver beyond the offside line is none.
TEST(LearnedFeatures, PassCandidateIsTheEvaluatorsBestPassAndNeverOffside) {
    Scene s;
    s.at(Vec2(0, 0));
    s.opponent(Vec2(-30, 30));
    s.teammate(2, Vec2(20, 0));
    s.teammate(3, Vec2(30, 10));  // beyond the offside line at x = 25
    s.view.offside_x = 25.0;
    const skills::OptionParams team;
    PassConfig through;
    through.through_passes = true;
    std::vector<Candidate> out;
    passCandidates(s.view, through, team, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, 2);
    EXPECT_EQ(out[0].target, Vec2(20.0 + team.through_lead_m, 0));
    // At the through speed, or, when one kick cannot send it that fast from where the ball
    // lies, the pass one kick can send now (the evaluator's judgement).
    const double dist = (out[0].target - s.view.ball.pos).norm();
    const double one_kick_end = skills::oneKickMaxSpeed(s.view, out[0].target) - dist * (1.0 - s.view.params().ball_decay);
    EXPECT_NEAR(out[0].end_speed, std::min(team.through_end_speed, one_kick_end), 1e-9);
    EXPECT_DOUBLE_EQ(out[0].crisp[1], 20.0 + team.through_lead_m);  // distance to the target

    PassConfig plain;
    plain.through_passes = false;
    passCandidates(s.view, plain, team, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].target, Vec2(20, 0));
    const double plain_end = skills::oneKickMaxSpeed(s.view, Vec2(20, 0)) - 20.0 * (1.0 - s.view.params().ball_decay);
    EXPECT_NEAR(out[0].end_speed, std::min(team.pass_end_speed, plain_end), 1e-9);
}

// A pass back toward our goal that, missed, would roll over our goal line between the posts
// is never offered (the ball rolls 15 m beyond the receiver at the 0.9 m/cycle arrival
// speed); the same distance square across the pitch is.
TEST(LearnedFeatures, NoPassThatRollsIntoOurGoalWhenMissed) {
    Scene s;
    s.at(Vec2(-35, 0));
    s.opponent(Vec2(20, 30));
    s.teammate(2, Vec2(-45, 0));   // 10 m back, straight at our goal 17.5 m away
    s.teammate(3, Vec2(-35, 12));  // 12 m square
    s.teammate(4, Vec2(-45, 25));  // back, but the line misses the goal by far
    std::vector<Candidate> out;
    passCandidates(s.view, PassConfig{}, skills::OptionParams{}, out);
    std::vector<int> ids;
    for (const Candidate& k : out) ids.push_back(k.id);
    EXPECT_EQ(ids, (std::vector<int>{3, 4}));
}

// With no safe direction the dribble offers nothing (the player then clears or holds), or,
// as in the thesis, every direction.
TEST(LearnedFeatures, NoSafeDribbleOffersNoneOrAll) {
    Scene s;
    s.at(Vec2(0, 0));
    for (int i = 0; i < 8; ++i) s.opponent(core::polar(1.2, core::deg2rad(45.0 * i)));
    std::vector<Candidate> out;
    DribbleConfig c;
    dribbleCandidates(s.view, c, out);
    EXPECT_TRUE(out.empty());
    c.unsafe_when_none_safe = true;
    dribbleCandidates(s.view, c, out);
    EXPECT_EQ(out.size(), 5u);  // the five directions that do not go back
}

TEST(LearnedFeatures, DribbleHasEightDirectionsFromMinusY) {
    Scene s;
    standard(s);
    DribbleConfig c;
    c.safe_margin_cycles = kNoMarginCheck;  // the thesis's geometry alone
    c.max_goal_angle_deg = 180.0;
    std::vector<Candidate> out;
    dribbleCandidates(s.view, c, out);
    ASSERT_EQ(out.size(), 8u);
    // Goal (52.5, 0) from (10, 5): atan2(-5, 42.5) = -6.7098 degrees.
    const double to_goal = std::atan2(-5.0, 42.5) * 180.0 / M_PI;
    const double dirs[8] = {-90, -45, 0, 45, 90, 135, 180, -135};
    // Opponent 1 is 16.7 deg from direction 0 (inside the 22.5-degree half cone), opponent 2
    // 2.3 deg from direction 180; both within 10 m.
    const int opp[8] = {0, 0, 1, 0, 0, 0, 1, 0};
    for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(out[static_cast<size_t>(i)].id, i);
        double diff = std::abs(dirs[i] - to_goal);
        if (diff > 180) diff = 360 - diff;
        EXPECT_NEAR(out[static_cast<size_t>(i)].crisp[1], diff, 1e-9) << "direction " << i;
        EXPECT_DOUBLE_EQ(out[static_cast<size_t>(i)].crisp[0], opp[i]) << "direction " << i;
        const Vec2 expect = Vec2(10, 5) + 10.0 * Vec2(std::cos(dirs[i] * M_PI / 180), std::sin(dirs[i] * M_PI / 180));
        EXPECT_NEAR((out[static_cast<size_t>(i)].target - expect).norm(), 0.0, 1e-9);
    }
    EXPECT_NEAR(dribbleDirection(0), -M_PI / 2, 1e-12);
}

TEST(LearnedFeatures, DribbleSkipsDirectionsLeavingThePitch) {
    Scene s;
    s.at(Vec2(10, 31));  // 3 m from the touch line (y = 34)
    DribbleConfig c;
    c.safe_margin_cycles = kNoMarginCheck;  // the thesis's geometry alone
    c.max_goal_angle_deg = 180.0;
    std::vector<Candidate> out;
    dribbleCandidates(s.view, c, out);
    // +y (90), +45 and +135 leave the pitch within 5 m (y = 34.5, 34.5 ... ): 5 remain.
    ASSERT_EQ(out.size(), 5u);
    for (const auto& k : out) EXPECT_TRUE(k.id != 3 && k.id != 4 && k.id != 5) << k.id;
    c.off_pitch_check_m = 0.0;
    dribbleCandidates(s.view, c, out);
    EXPECT_EQ(out.size(), 8u);
}

TEST(LearnedFeatures, ShootPointsConesGoalieAndDistance) {
    Scene s;
    s.at(Vec2(40, 0));
    s.opponent(Vec2(52, 3), true);  // their goalie: 14.04 deg up from the ball
    s.opponent(Vec2(47, -1));       // 8.13 deg down
    ShootConfig c;
    c.safe_margin_cycles = kNoMarginCheck;  // the thesis's geometry alone
    std::vector<Candidate> out;
    shootCandidates(s.view, c, out);
    ASSERT_EQ(out.size(), 7u);
    // Points y = 0, 2, -2, 4, -4, 6, -6 at x = 55; axis angles 0, +-7.59, +-14.93, +-21.80 deg.
    // In the 15-degree cone (7.5 each side): y=2 and y=4 the goalie (diff 6.45 and 0.89),
    // y=-2 and y=-4 the other (0.54 and 6.80); y=0 neither (8.13 and 14.04), y=+-6 neither.
    const double ys[7] = {0, 2, -2, 4, -4, 6, -6};
    const int opp[7] = {0, 1, 1, 1, 1, 0, 0};
    for (int i = 0; i < 7; ++i) {
        const auto& k = out[static_cast<size_t>(i)];
        EXPECT_EQ(k.id, static_cast<int>(ys[i]));
        EXPECT_DOUBLE_EQ(k.target.y(), ys[i]);
        EXPECT_DOUBLE_EQ(k.crisp[0], opp[i]) << "y " << ys[i];
        EXPECT_DOUBLE_EQ(k.crisp[1], std::abs(ys[i] - 3.0));
        EXPECT_NEAR(k.crisp[2], std::sqrt(225.0 + ys[i] * ys[i]), 1e-12);
    }
}

TEST(LearnedFeatures, NoShotFromTooFarAndUnseenGoalieAssumedCentral) {
    Scene s;
    s.at(Vec2(10, 5));  // 45.3 m from (55, 0)
    ShootConfig c;
    c.safe_margin_cycles = kNoMarginCheck;  // the thesis's geometry alone
    std::vector<Candidate> out;
    shootCandidates(s.view, c, out);
    EXPECT_TRUE(out.empty());
    s.at(Vec2(30, 0));
    shootCandidates(s.view, c, out);
    ASSERT_EQ(out.size(), 7u);
    EXPECT_DOUBLE_EQ(out[3].crisp[1], 4.0);  // y = 4, goalie assumed at y = 0
}

// The intercept-table filter: an opponent 4 m off the line (outside the 1 m clear line)
// but fast enough to take the ball first removes the receiver; the goalie standing in the
// shot's path removes the point; a dribble straight into an opponent is dropped.
TEST(LearnedFeatures, InterceptFilterDropsOptionsAnOpponentReachesFirst) {
    Scene s;
    s.at(Vec2(0, 0));
    s.teammate(2, Vec2(25, 0));
    s.teammate(3, Vec2(0, 15));
    s.opponent(Vec2(12, 4));
    std::vector<Candidate> out;
    PassConfig pass;
    passCandidates(s.view, pass, skills::OptionParams{}, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, 3);
    pass.safe_margin_cycles = kNoMarginCheck;
    passCandidates(s.view, pass, skills::OptionParams{}, out);
    EXPECT_EQ(out.size(), 2u);

    Scene d;
    d.at(Vec2(0, 0));
    d.opponent(Vec2(2.5, 0));
    DribbleConfig dribble;
    dribble.max_goal_angle_deg = 180.0;  // the directions away from him are the safe ones
    dribbleCandidates(d.view, dribble, out);
    for (const Candidate& k : out) EXPECT_NE(k.id, 2) << "direction 0 deg runs into him";
    EXPECT_FALSE(out.empty());
}

TEST(LearnedFeatures, InterceptFilterKeepsOnlyShotsTheGoalieCannotReach) {
    Scene s;
    s.at(Vec2(35, 0));
    s.opponent(Vec2(51, 0), true);
    std::vector<Candidate> out;
    ShootConfig shoot;
    shootCandidates(s.view, shoot, out);
    for (const Candidate& k : out) EXPECT_GE(std::abs(k.id), 4) << "the goalie covers y = " << k.id;
    shoot.safe_margin_cycles = kNoMarginCheck;
    shootCandidates(s.view, shoot, out);
    EXPECT_EQ(out.size(), 7u);
}

TEST(LearnedFeatures, DribbleKeepsOnlyDirectionsThatDoNotGoBack) {
    Scene s;
    s.at(Vec2(0, 0));  // their goal straight ahead (0 degrees)
    std::vector<Candidate> out;
    dribbleCandidates(s.view, DribbleConfig{}, out);
    std::vector<int> ids;
    for (const Candidate& k : out) ids.push_back(k.id);
    EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3, 4}));  // -90 .. +90 degrees
}

}  // namespace
}  // namespace fuzzball::agent::learned
