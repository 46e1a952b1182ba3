// Set plays (agent/set_plays.cpp) on hand-made world views: who takes our set play, the
// taker's approach, wait and kick (a pass to an open teammate, else long toward the goal),
// the others keeping clear of the ball in the opponents' set plays, and the move to the
// kick-off spot.
#include <gtest/gtest.h>

#include <variant>

#include "agent/set_plays.hpp"
#include "agent/team_config.hpp"

namespace fuzzball::agent {
namespace {

using core::Vec2;
namespace cmd = core::cmd;

class SetPlaysTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto c = loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
        ASSERT_TRUE(c) << c.error().message;
        config = *c;
        type = core::defaultPlayerType(sp);
        w.sp = &sp;
        w.self_type = &type;
        w.unum = 7;
        w.time = 100;
        w.mode = core::PlayMode::FreeKick_L;
        w.self.localized = true;
        w.self.stamina = 8000.0;
        w.ball.known = true;
        w.ball.pos_age_cycles = 0;
        w.ball.pos = Vec2(0.0, 0.0);
        e.mode = w.mode;
    }
    wm::PlayerState mate(int unum, Vec2 pos, bool goalie = false) {
        wm::PlayerState p;
        p.side = core::msg::Side::Left;
        p.unum = unum;
        p.pos = pos;
        p.goalie = goalie;
        p.age_cycles = 0;
        return p;
    }
    wm::PlayerState opponent(int unum, Vec2 pos) {
        wm::PlayerState p = mate(unum, pos);
        p.side = core::msg::Side::Right;
        return p;
    }
    core::ServerParams sp;
    core::PlayerType type;
    skills::WorldView w;
    GameEvents e;
    TeamConfig config;
};

TEST_F(SetPlaysTest, TheNearestFieldPlayerTakesIt) {
    SetPlays s(config);
    w.self.pos = Vec2(-5.0, 0.0);
    w.teammates = {mate(8, Vec2(-8.0, 0.0)), mate(1, Vec2(-1.0, 0.0), true)};
    EXPECT_TRUE(s.isTaker(w, e));  // the goalie nearer the ball does not count
    w.teammates.push_back(mate(9, Vec2(3.0, 0.0)));
    EXPECT_FALSE(s.isTaker(w, e));  // 9 is nearer
    // As near as 9 (within 0.5 m): the lower number goes, here 7.
    w.self.pos = Vec2(-3.2, 0.0);
    EXPECT_TRUE(s.isTaker(w, e));
    w.unum = 10;
    EXPECT_FALSE(s.isTaker(w, e));
    // After taker_timeout_cycles everyone within 5 m of the nearest goes too.
    w.self.pos = Vec2(-6.0, 0.0);
    EXPECT_FALSE(s.isTaker(w, e));
    e.cycles_in_mode = config.set_plays.taker_timeout_cycles;
    EXPECT_TRUE(s.isTaker(w, e));
    w.self.pos = Vec2(-9.0, 0.0);
    EXPECT_FALSE(s.isTaker(w, e));
}

TEST_F(SetPlaysTest, TakerGoesToTheBallWaitsThenPassesToTheOpenTeammate) {
    SetPlays s(config);
    PositioningFlc flc = config.formation.flc();
    w.teammates = {mate(9, Vec2(15.0, 8.0))};
    // Far from the ball: he runs (or turns) to it, no kick.
    w.self.pos = Vec2(-6.0, 0.0);
    auto c = s.take(w, e, flc);
    ASSERT_TRUE(c);
    EXPECT_TRUE(std::holds_alternative<cmd::Dash>(*c) || std::holds_alternative<cmd::Turn>(*c));
    // At the ball before taker_wait_cycles: no kick yet.
    w.self.pos = Vec2(-0.6, 0.0);
    for (int cycle = 0; cycle < config.set_plays.taker_wait_cycles; ++cycle) {
        e.cycles_in_mode = cycle;
        c = s.take(w, e, flc);
        EXPECT_FALSE(c && std::holds_alternative<cmd::Kick>(*c)) << "kicked after " << cycle << " cycles";
    }
    EXPECT_LT(s.lastTakeTime(), 0);
    // Then the kick, a pass to 9.
    e.cycles_in_mode = config.set_plays.taker_wait_cycles;
    const BallDecision d = s.setPlayKick(w);
    EXPECT_EQ(d.activity, Activity::Pass);
    EXPECT_EQ(d.candidate, 9);
    c = s.take(w, e, flc);
    ASSERT_TRUE(c);
    EXPECT_TRUE(std::holds_alternative<cmd::Kick>(*c));
    EXPECT_EQ(s.lastTakeTime(), w.time);
}

TEST_F(SetPlaysTest, NobodyOpenKicksLongTowardTheirGoal) {
    SetPlays s(config);
    w.self.pos = Vec2(-20.6, 10.0);
    w.ball.pos = Vec2(-20.0, 10.0);
    // The only teammate marked closely.
    w.teammates = {mate(9, Vec2(-5.0, 10.0))};
    w.opponents = {opponent(4, Vec2(-5.5, 10.0)), opponent(5, Vec2(-4.5, 10.5))};
    const BallDecision d = s.setPlayKick(w);
    EXPECT_EQ(d.activity, Activity::Clear);
    EXPECT_NEAR((d.target - w.ball.pos).norm(), 30.0, 1e-9);
    EXPECT_GT(d.target.x(), w.ball.pos.x() + 25.0);  // forward, toward (40, 0)
    EXPECT_LT(d.target.y(), w.ball.pos.y());
}

TEST_F(SetPlaysTest, InTheirSetPlayEveryoneKeepsClearOfTheBall) {
    SetPlays s(config);
    PositioningFlc flc = config.formation.flc();
    w.mode = core::PlayMode::FreeKick_R;
    PlaySituation situation = classifyPlayMode(w.mode, core::msg::Side::Left);
    ASSERT_FALSE(situation.ours);
    // Each player on his own positioning target (a fixed point: the target depends on where he
    // and the ball are), facing the ball: there he has nothing to do unless the ball is too
    // near. (Defenders hold a line behind the ball, never on a ball beside them: left out.)
    auto onTarget = [&](const Vec2& offset) {
        for (int i = 0; i < 30; ++i) {
            w.ball.pos = w.self.pos + offset;
            w.self.pos = positionTarget(config.formation, flc, w, std::nullopt, false).point;
        }
        w.ball.pos = w.self.pos + offset;
        w.self.body_rad = core::angleOf(offset);
        return (positionTarget(config.formation, flc, w, std::nullopt, false).point - w.self.pos).norm() < 0.3;
    };
    int checked = 0;
    for (int unum = 2; unum <= 11; ++unum) {
        w.unum = unum;
        w.self.pos = config.formation.slot(unum).zone.centre;
        // The ball 30 m away: he stays.
        if (onTarget(Vec2(30.0, 0.0))) {
            auto c = s.support(w, situation, flc, std::nullopt);
            EXPECT_FALSE(c && std::holds_alternative<cmd::Dash>(*c)) << unum << " runs although clear";
        }
        // The ball 1.5 m away: he leaves (a dash, or a turn away from the ball).
        if (!onTarget(Vec2(1.2, 0.9))) continue;
        ++checked;
        auto c = s.support(w, situation, flc, std::nullopt);
        EXPECT_TRUE(c) << unum << " stays 1.5 m from the ball";
    }
    EXPECT_GE(checked, 4);
    // The target itself: outsideCircle pushes a point radially out to the clearance.
    const Vec2 out = outsideCircle(Vec2(1.0, 0.0), Vec2(0.0, 0.0), config.set_plays.clearance_m);
    EXPECT_NEAR(out.norm(), config.set_plays.clearance_m, 1e-9);
    EXPECT_NEAR(out.y(), 0.0, 1e-9);
    EXPECT_EQ(outsideCircle(Vec2(20.0, 0.0), Vec2(0.0, 0.0), 9.65), Vec2(20.0, 0.0));
}

TEST_F(SetPlaysTest, BeforeKickOffMovesToTheKickOffSpotOnce) {
    SetPlays s(config);
    w.mode = core::PlayMode::BeforeKickOff;
    w.time = 1;
    w.self.pos = Vec2(-30.0, 20.0);
    const Vec2 spot = config.formation.slot(7).kickoff;
    auto c = s.beforeKickOff(w);
    ASSERT_TRUE(c);
    const auto* m = std::get_if<cmd::Move>(&*c);
    ASSERT_NE(m, nullptr);
    EXPECT_DOUBLE_EQ(m->x, spot.x());
    EXPECT_DOUBLE_EQ(m->y, spot.y());
    // There: no second move, he faces the ball.
    w.self.pos = spot;
    w.time = 2;
    c = s.beforeKickOff(w);
    EXPECT_FALSE(c && std::holds_alternative<cmd::Move>(*c));
}

}  // namespace
}  // namespace fuzzball::agent
