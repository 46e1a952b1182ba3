// The action effector's per-cycle rules, the play-mode classification, the baseline
// decision's if-else order, and who goes for the ball.
#include <gtest/gtest.h>

#include "agent/action_effector.hpp"
#include "agent/ball_roles.hpp"
#include "agent/baseline_decision.hpp"
#include "agent/client.hpp"
#include "agent/play_situation.hpp"
#include "agent/team_config.hpp"

namespace fuzzball::agent {
namespace {

using core::Vec2;
namespace cmd = core::cmd;

TEST(AgentEffector, OneBodyCommandFirstWins) {
    ActionEffector e;
    EXPECT_TRUE(e.setBody(cmd::Dash{100.0, std::nullopt}));
    EXPECT_FALSE(e.setBody(cmd::Turn{30.0}));
    e.add(cmd::Kick{50.0, 0.0});  // ignored: the slot is taken
    e.setNeck(cmd::TurnNeck{20.0});
    e.setNeck(cmd::TurnNeck{-10.0});  // the last neck turn counts (one per cycle)
    e.setView(cmd::ChangeView{cmd::ViewWidth::Normal, std::nullopt});
    e.say("hi");
    EXPECT_EQ(e.datagram(), "(dash 100)(turn_neck -10)(change_view normal)(say \"hi\")");
    const auto parsed = core::parsePlayerCommands(e.datagram());
    EXPECT_FALSE(parsed.error);
    EXPECT_EQ(parsed.commands.size(), 4u);
    e.clear();
    EXPECT_TRUE(e.empty());
    EXPECT_EQ(e.datagram(), "");
}

TEST(AgentEffector, OneSayACycleTheLaterWins) {
    ActionEffector e;
    e.say("c0");
    e.setNeck(cmd::TurnNeck{5.0});
    e.say("b0000000");
    EXPECT_EQ(e.datagram(), "(turn_neck 5)(say \"b0000000\")");
}

TEST(AgentEffector, NoBodyCommandKindsInTheOtherSlots) {
    for (const core::PlayerCommand& c :
         {core::PlayerCommand(cmd::Dash{}), core::PlayerCommand(cmd::Turn{}),
          core::PlayerCommand(cmd::Kick{}), core::PlayerCommand(cmd::Catch{}),
          core::PlayerCommand(cmd::Move{}), core::PlayerCommand(cmd::Tackle{})})
        EXPECT_TRUE(ActionEffector::isBodyCommand(c));
    EXPECT_FALSE(ActionEffector::isBodyCommand(cmd::TurnNeck{}));
    EXPECT_FALSE(ActionEffector::isBodyCommand(cmd::Say{}));
}

TEST(AgentRuntime, InitCommand) {
    ClientOptions o;
    o.team = "Fuzz";
    o.version = 19;
    EXPECT_EQ(initCommand(o), "(init Fuzz (version 19))");
    o.goalie = true;
    o.version = 15;
    EXPECT_EQ(initCommand(o), "(init Fuzz (version 15) (goalie))");
}

TEST(AgentSituation, SuffixesMeanAwardedOrOffendingTeam) {
    using core::PlayMode;
    const auto L = core::msg::Side::Left, R = core::msg::Side::Right;
    EXPECT_TRUE(classifyPlayMode(PlayMode::KickIn_L, L).ours);
    EXPECT_FALSE(classifyPlayMode(PlayMode::KickIn_L, R).ours);
    EXPECT_EQ(classifyPlayMode(PlayMode::CornerKick_R, R).kind, Situation::CornerKick);
    // Offside by the left team: the free kick that follows is the right team's.
    EXPECT_FALSE(classifyPlayMode(PlayMode::OffSide_L, L).ours);
    EXPECT_TRUE(classifyPlayMode(PlayMode::OffSide_L, R).ours);
    EXPECT_EQ(classifyPlayMode(PlayMode::AfterGoal_R, L).kind, Situation::BeforeKickOff);
    EXPECT_EQ(classifyPlayMode(PlayMode::DropBall, L).kind, Situation::PlayOn);
    EXPECT_TRUE(classifyPlayMode(PlayMode::IndFreeKick_R, R).indirect);
}

class WorldFixture : public ::testing::Test {
protected:
    void SetUp() override {
        auto c = loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
        ASSERT_TRUE(c) << c.error().message;
        config = *c;
        type = core::defaultPlayerType(sp);
        w.sp = &sp;
        w.self_type = &type;
        w.unum = 7;
        w.self.localized = true;
        w.ball.known = true;
        w.ball.pos_age_cycles = 0;
    }
    wm::PlayerState player(core::msg::Side side, int unum, Vec2 pos) {
        wm::PlayerState p;
        p.side = side;
        p.unum = unum;
        p.pos = pos;
        p.age_cycles = 0;
        return p;
    }
    core::ServerParams sp;
    core::PlayerType type;
    skills::WorldView w;
    TeamConfig config;
};

TEST_F(WorldFixture, BaselineShootsWhenCloseWithAClearLine) {
    w.self.pos = Vec2(40.0, 0.0);
    w.ball.pos = Vec2(40.5, 0.0);
    BaselineDecision d(config.baseline);
    GameEvents e;
    EXPECT_EQ(d.decide({w, e}).activity, Activity::Shoot);
    // A wall of opponents in front: no clear line, no teammate: dribble.
    for (int i = -8; i <= 8; i += 2)
        w.opponents.push_back(player(core::msg::Side::Right, 2 + (i + 8) / 2, Vec2(46.0, i)));
    EXPECT_EQ(d.decide({w, e}).activity, Activity::Dribble);
}

TEST_F(WorldFixture, BaselinePassesToTheMostForwardOpenTeammate) {
    w.self.pos = Vec2(0.0, 0.0);
    w.ball.pos = Vec2(0.5, 0.0);
    w.teammates.push_back(player(core::msg::Side::Left, 8, Vec2(10.0, 10.0)));
    w.teammates.push_back(player(core::msg::Side::Left, 9, Vec2(20.0, -10.0)));
    w.teammates.push_back(player(core::msg::Side::Left, 10, Vec2(25.0, 0.0)));
    // Teammate 10 is the most forward but covered: an opponent on the line to him.
    w.opponents.push_back(player(core::msg::Side::Right, 5, Vec2(22.0, 2.0)));
    BaselineDecision d(config.baseline);
    GameEvents e;
    const BallDecision b = d.decide({w, e});
    EXPECT_EQ(b.activity, Activity::Pass);
    EXPECT_EQ(b.candidate, 9);
}

TEST_F(WorldFixture, BaselineDribblesTowardTheGoalOtherwise) {
    w.self.pos = Vec2(-10.0, 5.0);
    w.ball.pos = Vec2(-9.5, 5.0);
    BaselineDecision d(config.baseline);
    GameEvents e;
    const BallDecision b = d.decide({w, e});
    EXPECT_EQ(b.activity, Activity::Dribble);
    EXPECT_GT(b.target.x(), w.self.pos.x());
}

// Step 3 of the baseline: pressed (an opponent within pressed_m of the ball) in our third
// with no safe pass -> clear, upfield. The same spot unpressed dribbles, and so does the same
// pressure beyond own_area_clear_x.
TEST_F(WorldFixture, BaselineClearsWhenPressedInOurThird) {
    BaselineDecision d(config.baseline);
    GameEvents e;
    const double pressed = config.baseline.pressed_m;
    ASSERT_LT(-30.0, config.baseline.own_area_clear_x);
    w.self.pos = Vec2(-30.0, 10.0);
    w.self.body_rad = 0.0;
    w.ball.pos = Vec2(-29.5, 10.0);
    // The presser beside the ball, off the dribble's way.
    w.opponents.push_back(player(core::msg::Side::Right, 9, w.ball.pos + Vec2(0.0, -(pressed - 1.0))));
    const BallDecision b = d.decide({w, e});
    EXPECT_EQ(b.activity, Activity::Clear);
    EXPECT_GT(b.target.x(), w.self.pos.x() + 10.0);
    // Unpressed: the opponent twice as far.
    w.opponents[0].pos = w.ball.pos + Vec2(0.0, -(pressed + 4.0));
    EXPECT_EQ(d.decide({w, e}).activity, Activity::Dribble);
    // Pressed, but in midfield: no clearing.
    w.self.pos = Vec2(-5.0, 10.0);
    w.ball.pos = Vec2(-4.5, 10.0);
    w.opponents[0].pos = w.ball.pos + Vec2(0.0, -(pressed - 1.0));
    EXPECT_NE(d.decide({w, e}).activity, Activity::Clear);
}

TEST_F(WorldFixture, OneChaserWhenViewsAgree) {
    // Three players around a ball; each judges from its own seat with the same positions.
    const Vec2 ball(0.0, 0.0);
    const std::vector<std::pair<int, Vec2>> team = {{6, Vec2(-5.0, 3.0)}, {7, Vec2(6.0, -1.0)},
                                                    {8, Vec2(-5.0, -3.0)}};
    for (double bx : {-6.0, -2.0, 0.0, 3.0, 8.0}) {
        int chasers = 0;
        for (const auto& [unum, pos] : team) {
            skills::WorldView v = w;
            v.unum = unum;
            v.self.pos = pos;
            v.self.body_rad = 0.0;
            v.ball.pos = Vec2(bx, 0.0);
            v.teammates.clear();
            for (const auto& [u2, p2] : team)
                if (u2 != unum) v.teammates.push_back(player(core::msg::Side::Left, u2, p2));
            if (judgeChase(v, config.roles, false).chase) ++chasers;
        }
        EXPECT_EQ(chasers, 1) << "ball x " << bx;
    }
    (void)ball;
}

// The second presser against a dribble: with the same view everywhere, exactly one player
// but the chaser meets the holder's run at our goal first, one standing goal-side of the
// ball, and his meeting point is on that run, between ball and goal.
TEST_F(WorldFixture, OneDribbleBlockerGoalSideWhenViewsAgree) {
    ASSERT_GT(config.roles.second_presser_run_speed, 0.0);  // the shipped value
    const std::vector<std::pair<int, Vec2>> team = {{2, Vec2(-30.0, -8.0)}, {3, Vec2(-36.0, -2.0)},
                                                    {4, Vec2(-36.0, 6.0)}, {7, Vec2(-27.0, 1.0)}};
    const int chaser = 7;
    const Vec2 goal = skills::WorldView::ourGoal();
    for (double by : {-6.0, 0.0, 4.0}) {
        std::vector<int> blockers;
        Vec2 blocker_pos = Vec2::Zero();
        for (const auto& [unum, pos] : team) {
            skills::WorldView v = w;
            v.unum = unum;
            v.self.pos = pos;
            v.ball.pos = Vec2(-28.0, by);
            v.teammates.clear();
            for (const auto& [u2, p2] : team)
                if (u2 != unum) v.teammates.push_back(player(core::msg::Side::Left, u2, p2));
            const DribbleBlock b = judgeDribbleBlock(v, config.roles, chaser);
            if (!b.self_blocks) continue;
            blockers.push_back(unum);
            blocker_pos = pos;
            const Vec2 to_goal = (goal - v.ball.pos).normalized();
            const Vec2 rel = b.point - v.ball.pos;
            EXPECT_NEAR(rel.x() * to_goal.y() - rel.y() * to_goal.x(), 0.0, 1e-9);  // on the run
            EXPECT_GT(rel.dot(to_goal), 0.0);
            EXPECT_LT(rel.norm(), (goal - v.ball.pos).norm());
        }
        ASSERT_EQ(blockers.size(), 1u) << "ball y " << by;
        EXPECT_NE(blockers[0], chaser);
        EXPECT_LT((blocker_pos - goal).norm(), (Vec2(-28.0, by) - goal).norm()) << "ball y " << by;
    }
    // Without a run speed nobody blocks the run.
    config.roles.second_presser_run_speed = 0.0;
    w.self.pos = Vec2(-36.0, -2.0);
    w.ball.pos = Vec2(-28.0, 0.0);
    EXPECT_FALSE(judgeDribbleBlock(w, config.roles, chaser).self_blocks);
}

TEST_F(WorldFixture, PositionValuePrefersNearAndFacing) {
    const Vec2 ball(10.0, 0.0);
    EXPECT_GT(positionValue(Vec2(8.0, 0.0), 0.0, ball), positionValue(Vec2(8.0, 0.0), core::kPi, ball));
    EXPECT_GT(positionValue(Vec2(8.0, 0.0), 0.0, ball), positionValue(Vec2(-8.0, 0.0), 0.0, ball));
}

}  // namespace
}  // namespace fuzzball::agent
