// WorldModel facade: message intake, play mode and score, bad input, offside line.
#include <gtest/gtest.h>

#include "worldmodel/world_model.hpp"

namespace fuzzball::wm {
namespace {

const char* kSenseBody0 =
    "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
    "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
    "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
    "(focus_point 0 0))";

TEST(worldmodel_WorldModel, InitHearAndScore) {
    WorldModel wm;
    wm.noteCommandsSent("(init TeamR (version 19))");
    ASSERT_TRUE(wm.onMessage("(init r 4 before_kick_off)").ok());
    EXPECT_EQ(wm.side(), Side::Right);
    EXPECT_EQ(wm.unum(), 4);
    EXPECT_EQ(wm.teamName(), "TeamR");
    EXPECT_EQ(wm.attackSign(), -1.0);
    ASSERT_TRUE(wm.onMessage("(hear 0 referee kick_off_l)").ok());
    EXPECT_EQ(wm.playMode(), core::PlayMode::KickOff_L);
    ASSERT_TRUE(wm.onMessage("(hear 50 referee goal_r_1)").ok());
    EXPECT_EQ(wm.ourScore(), 1);
    EXPECT_EQ(wm.theirScore(), 0);
    EXPECT_EQ(wm.playMode(), core::PlayMode::AfterGoal_R);
}

TEST(worldmodel_WorldModel, BadInputIsAnErrorNotACrash) {
    WorldModel wm;
    EXPECT_FALSE(wm.onMessage("(see 3 ((f c) 1").ok());
    EXPECT_FALSE(wm.onMessage("garbage").ok());
    EXPECT_FALSE(wm.onMessage("").ok());
    EXPECT_EQ(wm.time(), -1);
}

TEST(worldmodel_WorldModel, MoveInBeforeKickOffPlacesUsInOurFrame) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init r 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(kSenseBody0).ok());
    wm.noteCommandsSent("(move -10 5)");
    ASSERT_TRUE(wm.onMessage(kSenseBody0).ok());
    EXPECT_TRUE(wm.self().localized);
    EXPECT_NEAR(wm.self().pos.x(), 10.0, 1e-9);  // mirrored for the right team
    EXPECT_NEAR(wm.self().pos.y(), -5.0, 1e-9);
}

TEST(worldmodel_WorldModel, FullstateIsTruth) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(
        "(fullstate 6 (pmode play_on) (vmode high wide) (count 1 0 0 0 1 1 1 0 1) (arm (movable 4) "
        "(expires 19) (target 10 0) (count 1)) (score 0 0) ((b) 11.7924 0.260742 1.93455 0.0204516) "
        "((p l 1 g 0) -45 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)) ((p l 2 1) -0.5 0 0 "
        "0 0 30 10 -1.11022e-16 (focus_point 10 20) (stamina 8000 0.875019 1 130600)) ((p r 1 0) 20 0 "
        "0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)))").ok());
    EXPECT_TRUE(wm.fullstateMode());
    EXPECT_EQ(wm.playMode(), core::PlayMode::PlayOn);
    EXPECT_NEAR(wm.self().pos.x(), -0.5, 1e-9);
    EXPECT_NEAR(wm.self().neck_rad, core::deg2rad(30), 1e-9);
    EXPECT_NEAR(wm.ball().pos.x(), 11.7924, 1e-9);
    ASSERT_NE(wm.opponent(1), nullptr);
    EXPECT_NEAR(wm.opponent(1)->pos.x(), 20.0, 1e-9);
    ASSERT_NE(wm.teammate(1), nullptr);
    EXPECT_TRUE(wm.teammate(1)->goalie);
    // Offside line for the left team: second-last opponent. Only r1 is known, no goalie
    // flag -> their goalie is assumed on the goal line, so the line is r1's x = 20 (the ball
    // at 11.8 is behind it).
    EXPECT_NEAR(wm.offsideLineX(), 20.0, 1e-9);
    const auto ctl = wm.ballControl();
    EXPECT_EQ(ctl.who, BallControl::Who::Opponent);
    const auto table = wm.intercepts();
    EXPECT_GT(table.self_cycles, 0);
    EXPECT_EQ(table.opponents.size(), 1u);
}

}  // namespace
}  // namespace fuzzball::wm
