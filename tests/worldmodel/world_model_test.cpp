// WorldModel facade: message intake, play mode and score, bad input, offside line.
#include <gtest/gtest.h>

#include "core/messages/team_say.hpp"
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

// The view width of sense_body sets the half angle that decides what a see can show: in
// synch-see mode 30, 60 and 90 degrees (60, 120, 180 in all, as the server's visual sensor).
TEST(worldmodel_WorldModel, TheViewWidthGivesTheSynchSeeHalfAngle) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    const std::string sb = kSenseBody0;
    for (const auto& [width, half_deg] :
         {std::pair{"narrow", 30.0}, std::pair{"normal", 60.0}, std::pair{"wide", 90.0}}) {
        std::string m = sb;
        m.replace(m.find("high normal"), 11, std::string("high ") + width);
        ASSERT_TRUE(wm.onMessage(m).ok());
        EXPECT_NEAR(core::rad2deg(wm.viewHalfAngleRad()), half_deg, 1e-9) << width;
    }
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

// A play_on fullstate at cycle 6: the ball ("x y vx vy"), us as l2 at (-0.5, 0) facing +x,
// and opponent 1 of `opponent_type` at (20, 0) unless it is negative.
std::string fullstateAt6(const std::string& ball, int opponent_type = -1, const std::string& opponent_x = "20") {
    std::string s =
        "(fullstate 6 (pmode play_on) (vmode high normal) (count 1 0 0 0 1 1 1 0 1) (arm (movable 4) "
        "(expires 19) (target 10 0) (count 1)) (score 0 0) ((b) " + ball + ") "
        "((p l 2 0) -0.5 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600))";
    if (opponent_type >= 0)
        s += " ((p r 1 " + std::to_string(opponent_type) +
             ") " + opponent_x + " 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600))";
    return s + ")";
}

// The parts a fullstate does not replace keep coming from the see of the same cycle.
TEST(worldmodel_WorldModel, FullstatePartsNotTakenComeFromTheSee) {
    WorldModel wm;
    FullstateParts parts;
    parts.ball = false;
    parts.players = false;
    parts.types = false;
    wm.setFullstateParts(parts);
    wm.setTeamName("us");
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(
        fullstateAt6("11.7924 0.260742 1.93455 0.0204516", 0)).ok());
    EXPECT_NEAR(wm.self().pos.x(), -0.5, 1e-9);  // taken
    EXPECT_FALSE(wm.ball().known);                // not taken, not yet seen
    EXPECT_EQ(wm.opponent(1), nullptr);
    ASSERT_TRUE(wm.onMessage("(see 6 ((b) 10 0 0 0) ((p \"opp\" 3) 5 -90))").ok());
    ASSERT_TRUE(wm.ball().known);
    EXPECT_NEAR(wm.ball().pos.x(), 9.5, 0.2);  // where the see puts it, not the fullstate's 11.8
    EXPECT_NEAR(wm.ball().pos.y(), 0.0, 0.2);
    ASSERT_NE(wm.opponent(3), nullptr);
    EXPECT_NEAR(wm.opponent(3)->pos.x(), -0.5, 0.2);
    EXPECT_NEAR(wm.opponent(3)->pos.y(), -5.0, 0.2);
}

// The types alone: the opponents' positions stay with the sees, their types are known.
TEST(worldmodel_WorldModel, FullstateTypesWithoutThePlayers) {
    WorldModel wm;
    FullstateParts parts;
    parts.players = false;
    wm.setFullstateParts(parts);
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(
        fullstateAt6("0 0 0 0", 3)).ok());
    ASSERT_NE(wm.opponent(1), nullptr);
    EXPECT_EQ(wm.opponent(1)->type_id, 3);
    EXPECT_GT(wm.opponent(1)->age_cycles, 60);  // never seen: no position to use
}

TEST(worldmodel_WorldModel, AFullstateOfEveryPartMakesTheSeeRedundant) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(
        fullstateAt6("11.7924 0.260742 1.93455 0.0204516")).ok());
    ASSERT_TRUE(wm.onMessage("(see 6 ((b) 10 0 0 0))").ok());
    EXPECT_NEAR(wm.ball().pos.x(), 11.7924, 1e-9);
}

std::string senseBodyAt(int time) {
    std::string s = kSenseBody0;
    return s.replace(0, std::string("(sense_body 0").size(), "(sense_body " + std::to_string(time));
}

std::string teammateSays(int time, const core::msg::BallSay& b) {
    return "(hear " + std::to_string(time) + " 30 our 5 \"" + core::msg::encodeBallSay(b) + "\")";
}

// A teammate's kick as he says it: the ball's state for the cycle it is stamped with.
TEST(worldmodel_WorldModel, AHeardKickSetsTheBallForItsCycle) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 play_on)").ok());
    ASSERT_TRUE(wm.onMessage(senseBodyAt(0)).ok());
    ASSERT_TRUE(wm.onMessage(teammateSays(0, {Vec2(10.0, 5.0), Vec2(1.0, 0.5)})).ok());
    ASSERT_TRUE(wm.ball().known);
    EXPECT_NEAR(wm.ball().pos.x(), 10.0, 0.03);
    EXPECT_NEAR(wm.ball().pos.y(), 5.0, 0.03);
    EXPECT_NEAR(wm.ball().vel.x(), 1.0, 0.01);
    // Heard before the sense_body of its cycle: it waits for that step.
    ASSERT_TRUE(wm.onMessage(teammateSays(1, {Vec2(-20.0, 3.0), Vec2(-2.0, 0.0)})).ok());
    EXPECT_NEAR(wm.ball().pos.x(), 10.0, 0.03);
    wm.noteCommandsSent(std::vector<core::PlayerCommand>{});
    ASSERT_TRUE(wm.onMessage(senseBodyAt(1)).ok());
    EXPECT_NEAR(wm.ball().pos.x(), -20.0, 0.05);
    EXPECT_NEAR(wm.ball().vel.x(), -2.0, 0.05);
    // One stamped with a cycle gone by says nothing of the ball now.
    ASSERT_TRUE(wm.onMessage(teammateSays(0, {Vec2(30.0, 0.0), Vec2(0.0, 0.0)})).ok());
    EXPECT_NEAR(wm.ball().pos.x(), -20.0, 0.05);
    // An opponent's message is not ours to decode.
    ASSERT_TRUE(wm.onMessage("(hear 1 -30 opp \"" + core::msg::encodeBallSay({Vec2(30.0, 0.0), Vec2()}) + "\")").ok());
    EXPECT_NEAR(wm.ball().pos.x(), -20.0, 0.05);
}

std::string teammateClaims(int time, const core::msg::BallSay& b) {
    return "(hear " + std::to_string(time) + " 30 our 5 \"" + core::msg::encodeClaimWithBall(2, b) + "\")";
}

// A claim's ball is a measurement with the sigmas it says; it refreshes the estimate but is
// not a see of ours, so we do not say it on.
TEST(worldmodel_WorldModel, AClaimsBallTellsAListenerWhoDidNotSeeIt) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 play_on)").ok());
    ASSERT_TRUE(wm.onMessage(senseBodyAt(0)).ok());
    ASSERT_TRUE(wm.onMessage(teammateClaims(0, {Vec2(10.0, 5.0), Vec2(1.0, 0.5), 0.4, 0.16})).ok());
    ASSERT_TRUE(wm.ball().known);
    EXPECT_NEAR(wm.ball().pos.x(), 10.0, 0.03);
    EXPECT_NEAR(wm.ball().vel.y(), 0.5, 0.01);
    EXPECT_NEAR(wm.ball().pos_sigma_m, 0.4, 1e-6);
    EXPECT_EQ(wm.ball().pos_age_cycles, 0);
    EXPECT_GT(wm.ball().seen_age_cycles, 100);
    EXPECT_FALSE(wm.ballToSay(nullptr));
}

// A ball we saw last cycle is ours: a word the model cannot explain (the speaker missed the
// kick we saw) is left out; one it explains is fused by the sigmas.
TEST(worldmodel_WorldModel, AWordDoesNotOverwriteABallSeenLastCycle) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(fullstateAt6("5 0 0 0")).ok());
    ASSERT_TRUE(wm.onMessage("(hear 6 referee play_on)").ok());
    wm.noteCommandsSent(std::vector<core::PlayerCommand>{});
    ASSERT_TRUE(wm.onMessage(senseBodyAt(7)).ok());
    EXPECT_EQ(wm.ball().seen_age_cycles, 1);
    ASSERT_TRUE(wm.onMessage(teammateClaims(7, {Vec2(-20.0, 3.0), Vec2(), 0.1, 0.02})).ok());
    EXPECT_NEAR(wm.ball().pos.x(), 5.0, 1e-6);
    // 1.5 m off: a kick would explain it, but we would have seen that kick.
    ASSERT_TRUE(wm.onMessage(teammateClaims(7, {Vec2(6.5, 0.0), Vec2(1.0, 0.0), 0.1, 0.02})).ok());
    EXPECT_NEAR(wm.ball().pos.x(), 5.0, 1e-6);
    EXPECT_NEAR(wm.ball().vel.x(), 0.0, 1e-6);
    ASSERT_TRUE(wm.onMessage(teammateClaims(7, {Vec2(5.04, 0.0), Vec2(), 0.05, 0.02})).ok());
    EXPECT_NEAR(wm.ball().pos.x(), 5.0, 0.03);
    EXPECT_EQ(wm.ball().seen_age_cycles, 1);
}

// What a player says of a ball he saw this cycle: where it will be a cycle on, with the
// sigmas of his estimate; nothing once the see is a cycle old; after his kick, the kick's.
TEST(worldmodel_WorldModel, TheBallSaidIsTheSeenBallAStepOn) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(fullstateAt6("4 1 1 0")).ok());
    const auto said = wm.ballToSay(nullptr);
    ASSERT_TRUE(said);
    EXPECT_NEAR(said->pos.x(), 5.0, 1e-6);
    EXPECT_NEAR(said->vel.x(), 0.94, 1e-6);
    EXPECT_GT(said->pos_sigma_m, 0.0);
    EXPECT_LT(said->pos_sigma_m, 0.1);
    WorldModel kicker;
    ASSERT_TRUE(kicker.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(kicker.onMessage(fullstateAt6("0 0 0 0")).ok());
    const core::cmd::Kick kick{100.0, 0.0};
    const auto kicked = kicker.ballToSay(&kick);
    ASSERT_TRUE(kicked);
    EXPECT_NEAR(kicked->pos.x(), kicker.ballAfterKick(kick)->pos.x(), 1e-9);
    EXPECT_GT(kicked->vel.x(), 2.0);
    wm.noteCommandsSent(std::vector<core::PlayerCommand>{});
    ASSERT_TRUE(wm.onMessage(senseBodyAt(7)).ok());
    EXPECT_FALSE(wm.ballToSay(nullptr));
}

// A word on an opponent is taken by a listener who has not seen him in the last cycle (an
// unnamed track there is taken to be him), as a cycle old; one seen last cycle stays ours.
TEST(worldmodel_WorldModel, AClaimsOpponentsTellAListenerWhoDidNotSeeThem) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(fullstateAt6("0 0 0 0", 0)).ok());  // opponent 1 at (20, 0)
    wm.noteCommandsSent(std::vector<core::PlayerCommand>{});
    ASSERT_TRUE(wm.onMessage(senseBodyAt(7)).ok());
    const std::string said = core::msg::encodeClaimWithOpponents(3, {{1, Vec2(25.0, 3.0)}, {9, Vec2(-10.0, 8.0)}});
    ASSERT_TRUE(wm.onMessage("(hear 7 30 our 5 \"" + said + "\")").ok());
    ASSERT_NE(wm.opponent(1), nullptr);
    EXPECT_NEAR(wm.opponent(1)->pos.x(), 20.0, 1e-6);  // seen last cycle: ours
    ASSERT_NE(wm.opponent(9), nullptr);
    EXPECT_NEAR(wm.opponent(9)->pos.x(), -10.0, 0.1);
    EXPECT_NEAR(wm.opponent(9)->pos.y(), 8.0, 0.1);
    EXPECT_EQ(wm.opponent(9)->age_cycles, 1);
    EXPECT_LT(wm.opponent(9)->pos_sigma_m, 1.0);
    // Two cycles on, number 1 is no longer fresh: the word is taken.
    for (int t = 8; t <= 9; ++t) {
        wm.noteCommandsSent(std::vector<core::PlayerCommand>{});
        ASSERT_TRUE(wm.onMessage(senseBodyAt(t)).ok());
    }
    const std::string again = core::msg::encodeClaimWithOpponents(3, {{1, Vec2(25.0, 3.0)}});
    ASSERT_TRUE(wm.onMessage("(hear 9 30 our 5 \"" + again + "\")").ok());
    EXPECT_NEAR(wm.opponent(1)->pos.x(), 25.0, 0.1);
    EXPECT_EQ(wm.opponent(1)->age_cycles, 1);
}

// What a player says of the opponents: those he saw in the last cycle within 20 m of him, a
// step on (fullstate: seen this cycle, standing).
TEST(worldmodel_WorldModel, TheOpponentsSaidAreTheFreshOnesNearUs) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(fullstateAt6("15 0 0 0", 0, "12")).ok());
    const std::vector<core::msg::PlayerSay> said = wm.opponentsToSay();
    ASSERT_EQ(said.size(), 1u);
    EXPECT_EQ(said[0].unum, 1);
    EXPECT_NEAR(said[0].pos.x(), 12.0, 1e-6);
    for (int t = 7; t <= 8; ++t) {
        wm.noteCommandsSent(std::vector<core::PlayerCommand>{});
        ASSERT_TRUE(wm.onMessage(senseBodyAt(t)).ok());
    }
    EXPECT_TRUE(wm.opponentsToSay().empty());  // two cycles old
    WorldModel far;
    ASSERT_TRUE(far.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(far.onMessage(fullstateAt6("15 0 0 0", 0, "25")).ok());
    EXPECT_TRUE(far.opponentsToSay().empty());  // 25.5 m from us: known too roughly
}

// What the kicker says is what his own world model predicts of his kick a cycle later.
TEST(worldmodel_WorldModel, TheKickSaidIsTheKickPredicted) {
    WorldModel wm;
    ASSERT_TRUE(wm.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(wm.onMessage(
        fullstateAt6("0 0 0 0")).ok());
    const core::cmd::Kick kick{100.0, 0.0};
    const auto said = wm.ballAfterKick(kick);
    ASSERT_TRUE(said);
    // kick_power_rate 0.027, 0.115 m between the ball's and the player's edges of 0.7 margin.
    const double accel = 100.0 * 0.027 * (1.0 - 0.25 * 0.115 / 0.7);
    EXPECT_NEAR(said->pos.x(), accel, 1e-6);
    EXPECT_NEAR(said->pos.y(), 0.0, 1e-9);
    EXPECT_NEAR(said->vel.x(), accel * 0.94, 1e-6);
    // The world model's own step with that kick puts the ball where he said.
    wm.noteCommandsSent(std::vector<core::PlayerCommand>{kick});
    ASSERT_TRUE(wm.onMessage(senseBodyAt(7)).ok());
    EXPECT_NEAR(wm.ball().pos.x(), said->pos.x(), 1e-6);
    EXPECT_NEAR(wm.ball().vel.x(), said->vel.x(), 1e-6);
    // A ball out of reach is not kicked.
    WorldModel far;
    ASSERT_TRUE(far.onMessage("(init l 2 before_kick_off)").ok());
    ASSERT_TRUE(far.onMessage(
        fullstateAt6("3 0 0 0")).ok());
    EXPECT_FALSE(far.ballAfterKick(kick));
}

}  // namespace
}  // namespace fuzzball::wm
