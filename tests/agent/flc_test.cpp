// The positioning FLC (thesis figure 3.6): the rule table's corners, monotone surface in the
// ball's x (and the agent's), memberships, and the formation's positioning rule.
#include <gtest/gtest.h>

#include <algorithm>

#include "agent/formation.hpp"
#include "agent/get_open.hpp"
#include "agent/positioning_flc.hpp"
#include "agent/team_config.hpp"
#include "skills/ball_options.hpp"

namespace fuzzball::agent {
namespace {

PositioningFlc defaultFlc() { return PositioningFlc(FieldLabels{}, FieldLabels{}, PostureOffsets{}); }

TEST(AgentFlc, RuleTableIsTheThesis) {
    // Rows: agent near our goal, mid-field, near their goal; columns: ball likewise.
    const Posture table[3][3] = {
        {Posture::MoreDefensive, Posture::LessDefensive, Posture::Neutral},
        {Posture::LessDefensive, Posture::Neutral, Posture::LessOffensive},
        {Posture::Neutral, Posture::LessOffensive, Posture::MoreOffensive}};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) EXPECT_EQ(PositioningFlc::rule(a, b), table[a][b]) << a << b;
}

TEST(AgentFlc, CornersGiveThePostureOffsets) {
    const PositioningFlc flc = defaultFlc();
    const PostureOffsets o;
    // At the field ends only one label of each input is active: the corner rule alone fires.
    EXPECT_DOUBLE_EQ(flc.offset(-52.5, -52.5), o.x_m[0]);  // more defensive
    EXPECT_DOUBLE_EQ(flc.offset(52.5, -52.5), o.x_m[2]);   // neutral
    EXPECT_DOUBLE_EQ(flc.offset(-52.5, 52.5), o.x_m[2]);   // neutral
    EXPECT_DOUBLE_EQ(flc.offset(52.5, 52.5), o.x_m[4]);    // more offensive
    EXPECT_DOUBLE_EQ(flc.offset(0.0, 0.0), o.x_m[2]);      // mid/mid: neutral
    EXPECT_DOUBLE_EQ(flc.offset(0.0, -52.5), o.x_m[1]);    // less defensive
    EXPECT_DOUBLE_EQ(flc.offset(52.5, 0.0), o.x_m[3]);     // less offensive
}

TEST(AgentFlc, SurfaceIsMonotoneInBallAndAgentX) {
    const PositioningFlc flc = defaultFlc();
    for (double agent = -52.5; agent <= 52.5; agent += 2.5) {
        double prev = -1e9;
        for (double ball = -52.5; ball <= 52.5; ball += 0.5) {
            const double v = flc.offset(ball, agent);
            EXPECT_GE(v, prev - 1e-9) << "ball " << ball << " agent " << agent;
            prev = v;
        }
    }
    for (double ball = -52.5; ball <= 52.5; ball += 2.5) {
        double prev = -1e9;
        for (double agent = -52.5; agent <= 52.5; agent += 0.5) {
            const double v = flc.offset(ball, agent);
            EXPECT_GE(v, prev - 1e-9) << "ball " << ball << " agent " << agent;
            prev = v;
        }
    }
}

TEST(AgentFlc, MembershipsSumToOneWithInterlockedLabels) {
    for (double x = -60.0; x <= 60.0; x += 0.7) {
        const auto m = PositioningFlc::memberships(FieldLabels{}, x);
        EXPECT_NEAR(m[0] + m[1] + m[2], 1.0, 1e-12) << x;
    }
    const auto m = PositioningFlc::memberships(FieldLabels{}, -17.5);
    EXPECT_NEAR(m[0], 0.5, 1e-12);
    EXPECT_NEAR(m[1], 0.5, 1e-12);
}

// The shipped formation and a bare view of one player (the ball known, no one else seen).
class AgentFormation : public ::testing::Test {
protected:
    void SetUp() override {
        auto cfg = loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
        ASSERT_TRUE(cfg) << cfg.error().message;
        f = cfg->formation;
        t = core::defaultPlayerType(sp);
        w.sp = &sp;
        w.self_type = &t;
    }
    Formation f;
    core::ServerParams sp;
    core::PlayerType t;
    skills::WorldView w;
};

TEST_F(AgentFormation, TargetFollowsTheBallAndCoversAnOpponentInTheZone) {
    const PositioningFlc flc = f.flc();
    w.unum = 7;
    w.self.pos = f.slot(7).zone.centre;
    w.ball.known = true;
    double prev = -1e9, first = 0.0;
    int forward_steps = 0;
    for (double bx = -50.0; bx <= 50.0; bx += 5.0) {
        w.ball.pos = core::Vec2(bx, 0.0);
        const PositionTarget p = positionTarget(f, flc, w, std::nullopt, true);
        EXPECT_GE(p.point.x(), prev - 1e-9);  // never back as the ball goes upfield
        EXPECT_TRUE(f.slot(7).zone.contains(p.point));
        if (bx == -50.0) first = p.point.x();
        else if (p.point.x() > prev + 1e-6) ++forward_steps;
        prev = p.point.x();
    }
    // ... and really forward (13.2 m from ball x -50 to +50 measured), step by step, not in
    // one jump.
    EXPECT_GT(prev - first, 10.0) << "from " << first << " to " << prev;
    EXPECT_GE(forward_steps, 8);
    // An opponent enters the zone while the ball is theirs: stand goal-side of him.
    wm::PlayerState opp;
    opp.side = core::msg::Side::Right;
    opp.pos = f.slot(7).zone.centre + core::Vec2(3.0, 2.0);
    opp.age_cycles = 0;
    w.opponents.push_back(opp);
    w.ball.pos = core::Vec2(-20.0, 0.0);
    const PositionTarget cover = positionTarget(f, flc, w, std::nullopt, false);
    EXPECT_TRUE(cover.covering);
    EXPECT_NEAR((cover.point - opp.pos).norm(), f.cover_distance_m, 1e-9);
    EXPECT_LT((cover.point - skills::WorldView::ourGoal()).norm(),
              (opp.pos - skills::WorldView::ourGoal()).norm());
    // Offside line: never beyond it.
    w.opponents.clear();
    w.unum = 10;
    w.self.pos = f.slot(10).zone.centre;
    w.ball.pos = core::Vec2(40.0, 0.0);
    const PositionTarget fwd = positionTarget(f, flc, w, 20.0, true);
    EXPECT_LE(fwd.point.x(), 20.0 - f.onside_margin_m + 1e-9);
}

// The ball not ours: midfielders behind the ball and forwards near it (one block), the
// defenders on their line, except the marker of an opponent near our goal, who leaves it.
TEST_F(AgentFormation, DefendsAsOneBlockAndMarksNearGoalTightly) {
    const PositioningFlc flc = f.flc();
    w.ball.known = true;
    w.ball.pos = core::Vec2(-20.0, 0.0);
    for (int unum : {6, 7, 8, 9}) {
        w.unum = unum;
        w.self.pos = f.slot(unum).zone.centre;
        const PositionTarget p = positionTarget(f, flc, w, std::nullopt, false);
        EXPECT_LE(p.point.x(), w.ball.pos.x() - f.midfield_behind_ball_m + 1e-9) << unum;
        EXPECT_GE(p.point.x(), defensiveLineX(f, w.ball.pos.x()) - 1e-9) << unum;
    }
    for (int unum : {10, 11}) {
        w.unum = unum;
        w.self.pos = f.slot(unum).zone.centre;
        const PositionTarget p = positionTarget(f, flc, w, std::nullopt, false);
        EXPECT_LE(p.point.x(), w.ball.pos.x() + f.forward_ahead_of_ball_m + 1e-9) << unum;
    }
    // Defender 3 and an opponent in his zone just in front of the line.
    w.unum = 3;
    w.self.pos = f.slot(3).zone.centre;
    w.ball.pos = core::Vec2(-22.0, -5.0);
    const double line = defensiveLineX(f, w.ball.pos.x());
    ASSERT_EQ(line, std::clamp(w.ball.pos.x() - f.line_behind_ball_m, f.line_min_x, f.line_max_x));
    wm::PlayerState opp;
    opp.side = core::msg::Side::Right;
    opp.age_cycles = 0;
    opp.pos = core::Vec2(line + 4.0, -20.0);  // far from our goal: the line holds
    ASSERT_GT((opp.pos - skills::WorldView::ourGoal()).norm(), f.tight_mark_goal_dist_m);
    w.opponents = {opp};
    w.self.pos = core::Vec2(line, -18.0);
    PositionTarget p = positionTarget(f, flc, w, std::nullopt, false);
    EXPECT_LE(p.point.x(), line + 1e-9);
    opp.pos = core::Vec2(-30.0, -4.0);  // 23 m from our goal: marked goal-side, off the line
    ASSERT_GT(opp.pos.x() - f.cover_distance_m, line);
    w.opponents = {opp};
    w.self.pos = core::Vec2(line, -4.0);
    p = positionTarget(f, flc, w, std::nullopt, false);
    EXPECT_TRUE(p.covering);
    EXPECT_GT(p.point.x(), line + 1.0);
    EXPECT_NEAR((p.point - opp.pos).norm(), f.cover_distance_m, 1e-9);
}

// The ball deep in our half, beyond where the line may stand: nobody stays upfield of it;
// defenders and midfielders drop goal-side of the ball (the line never deeper than its floor).
TEST_F(AgentFormation, NobodyStaysUpfieldOfABallDeepInOurHalf) {
    const PositioningFlc flc = f.flc();
    w.ball.known = true;
    for (double ball_x : {-44.0, -47.0, -51.0}) {
        w.ball.pos = core::Vec2(ball_x, 6.0);
        const double line = defensiveLineX(f, ball_x);
        EXPECT_LE(line, std::max(ball_x - f.goal_side_of_ball_m, f.deepest_line_x) + 1e-9);
        EXPECT_GE(line, f.deepest_line_x - 1e-9);
        for (int unum = 2; unum <= 9; ++unum) {
            w.unum = unum;
            w.self.pos = f.slot(unum).zone.centre;
            const PositionTarget p = positionTarget(f, flc, w, std::nullopt, false);
            if (!p.covering) {
                EXPECT_LE(p.point.x(), std::max(line, ball_x - 1.0) + 1e-9)
                    << "unum " << unum << " ball x " << ball_x;
            }
        }
    }
}

// We have the ball and an opponent marks a player's formation point, so the passer would not
// pass there: the player moves (within the open radius) to a spot the passer finds safe; with
// nobody near, or getting open off, he keeps his point; never offside.
TEST_F(AgentFormation, GetsOpenFromAMarker) {
    f.open_radius_m = 5.0;
    skills::OptionParams pass;
    pass.through_passes = false;
    w.unum = 7;
    w.ball.known = true;
    w.ball.pos = core::Vec2(-10.0, 0.0);
    const core::Vec2 target(5.0, 0.0);
    w.self.pos = target;
    // The passer's judgement: safe or not with the receiver standing at `to`.
    auto passable = [&](const core::Vec2& to) {
        skills::WorldView passer = w;
        passer.self.pos = w.ball.pos - core::Vec2(0.5, 0.0);
        wm::PlayerState mate;
        mate.side = core::msg::Side::Left;
        mate.unum = 7;
        mate.age_cycles = 0;
        mate.pos = to;
        passer.teammates = {mate};
        return skills::bestPassTo(passer, pass, 0).has_value();
    };
    EXPECT_EQ(openPoint(f, pass, w, target, std::nullopt), target);  // nobody in the way
    ASSERT_TRUE(passable(target));

    wm::PlayerState opp;
    opp.side = core::msg::Side::Right;
    opp.unum = 4;
    opp.age_cycles = 0;
    opp.pos = core::Vec2(6.5, 1.0);
    w.opponents = {opp};
    ASSERT_FALSE(passable(target)) << "the marker must make the formation point unsafe";
    const core::Vec2 open = openPoint(f, pass, w, target, std::nullopt);
    EXPECT_GT((open - target).norm(), 1.0);
    EXPECT_LE((open - target).norm(), f.open_radius_m + 1e-9);
    EXPECT_TRUE(passable(open)) << open.x() << "," << open.y();

    const core::Vec2 onside = openPoint(f, pass, w, target, 5.5);
    EXPECT_LE(onside.x(), 5.5 - f.onside_margin_m + 1e-9);
    EXPECT_TRUE(passable(onside)) << onside.x() << "," << onside.y();

    f.open_radius_m = 0.0;
    EXPECT_EQ(openPoint(f, pass, w, target, std::nullopt), target);
}

}  // namespace
}  // namespace fuzzball::agent
