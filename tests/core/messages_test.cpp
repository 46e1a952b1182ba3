// Unit tests of every server-message parser (core/messages/), on the real examples of the
// reference (sections 1, 2, 9) and hand-written variants of protocols 15-18 and older forms.
#include <gtest/gtest.h>

#include "core/field.hpp"
#include "core/messages/list_reader.hpp"
#include "core/messages/server_message.hpp"

#include <cmath>
#include <random>

namespace fuzzball::core {
namespace {

template <class T>
T parseAs(std::string_view text) {
    auto r = parseServerMessage(text);
    if (!r) {
        ADD_FAILURE() << r.error().describe() << "\n  " << text;
        return T{};
    }
    if (!std::holds_alternative<T>(*r)) {
        ADD_FAILURE() << "parsed as " << messageTypeName(*r) << ": " << text;
        return T{};
    }
    return std::get<T>(std::move(*r));
}

Error parseError(std::string_view text) {
    auto r = parseServerMessage(text);
    if (r) {
        ADD_FAILURE() << "parsed as " << messageTypeName(*r) << ": " << text;
        return {};
    }
    return r.error();
}

// The parsers' fast decimal path gives exactly parseNumber's (strtod's) double.
TEST(FastNumber, AgreesWithParseNumber) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> digit(0, 9), len(1, 17), coin(0, 3);
    long checked = 0;
    for (int i = 0; i < 200000; ++i) {
        std::string t;
        if (coin(rng) == 0) t += '-';
        const int n = len(rng);
        const int dot = coin(rng) == 0 ? -1 : std::uniform_int_distribution<int>(0, n)(rng);
        for (int k = 0; k < n; ++k) {
            if (k == dot) t += '.';
            t += static_cast<char>('0' + digit(rng));
        }
        if (dot == n) t += '.';
        const auto fast = msg::fastNumber(t);
        const auto slow = parseNumber(t);
        ASSERT_EQ(fast.has_value(), slow.has_value()) << t;
        if (fast) {
            ASSERT_EQ(*fast, *slow) << t;
            ASSERT_EQ(std::signbit(*fast), std::signbit(*slow)) << t;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100000);
    for (const char* t : {"-0", "0", ".5", "-.5", "5.", "+3", "1e-16", "-1.11022e-16", "nan",
                          "inf", "", "-", ".", "-.", "1.2.3", "0.1", "0.3", "62.7", "130600",
                          "123456789012345", "1234567890123456", "0.000000000000001"}) {
        const auto fast = msg::fastNumber(t);
        const auto slow = parseNumber(t);
        ASSERT_EQ(fast.has_value(), slow.has_value()) << t;
        if (fast) {
            EXPECT_EQ(*fast, *slow) << t;
            EXPECT_EQ(std::signbit(*fast), std::signbit(*slow)) << t;
        }
    }
}

// ---- init / reconnect / error / warning / ok -------------------------------------------

TEST(InitReply, PlayerTrainerOnlineCoach) {
    const auto p = parseAs<msg::InitReply>("(init l 2 before_kick_off)");
    EXPECT_EQ(p.client, msg::InitReply::Client::Player);
    EXPECT_EQ(p.side, msg::Side::Left);
    EXPECT_EQ(p.unum, 2);
    EXPECT_EQ(p.play_mode, PlayMode::BeforeKickOff);
    const auto r = parseAs<msg::InitReply>("(init r 11 play_on)");
    EXPECT_EQ(r.side, msg::Side::Right);
    EXPECT_EQ(r.play_mode, PlayMode::PlayOn);
    EXPECT_EQ(parseAs<msg::InitReply>("(init ok)").client, msg::InitReply::Client::Trainer);
    const auto c = parseAs<msg::InitReply>("(init r ok)");
    EXPECT_EQ(c.client, msg::InitReply::Client::OnlineCoach);
    EXPECT_EQ(c.side, msg::Side::Right);
}

TEST(InitReply, Malformed) {
    EXPECT_EQ(parseError("(init x 2 play_on)").offset, 6u);
    EXPECT_EQ(parseError("(init l 12 play_on)").offset, 8u);
    EXPECT_EQ(parseError("(init l 2 no_such_mode)").offset, 10u);
    EXPECT_EQ(parseError("(init l 2)").offset, 9u);  // missing: at the closing parenthesis
    EXPECT_EQ(parseError("(init l 2 play_on extra)").offset, 18u);
}

TEST(ReconnectReply, SideAndMode) {
    const auto r = parseAs<msg::ReconnectReply>("(reconnect r before_kick_off)");
    EXPECT_EQ(r.side, msg::Side::Right);
    EXPECT_EQ(r.play_mode, PlayMode::BeforeKickOff);
}

TEST(ErrorWarningOk, Reasons) {
    EXPECT_EQ(parseAs<msg::ErrorReply>("(error illegal_command_form)").reason,
              "illegal_command_form");
    EXPECT_EQ(parseAs<msg::ErrorReply>("(error no team with name Foo)").reason,
              "no team with name Foo");
    EXPECT_EQ(parseAs<msg::ErrorReply>("(error no_more_player_or_goalie_or_illegal_client_version)")
                  .reason,
              "no_more_player_or_goalie_or_illegal_client_version");
    EXPECT_EQ(parseAs<msg::WarningReply>("(warning message_not_null_terminated)").reason,
              "message_not_null_terminated");
    EXPECT_FALSE(parseServerMessage("(error)"));
    const auto ok = parseAs<msg::OkReply>("(ok synch_see)");
    EXPECT_EQ(ok.command, "synch_see");
    EXPECT_TRUE(ok.args.empty());
    const auto cpt = parseAs<msg::OkReply>("(ok change_player_type TeamL 2 3)");
    EXPECT_EQ(cpt.command, "change_player_type");
    EXPECT_EQ(cpt.args, (std::vector<std::string>{"TeamL", "2", "3"}));
    const auto clang = parseAs<msg::OkReply>("(ok clang (ver 7 8))");
    EXPECT_EQ(clang.args, (std::vector<std::string>{"(ver 7 8)"}));
    EXPECT_EQ(parseAs<msg::OkReply>("(ok eye on)").args[0], "on");
}

TEST(TeamNames, BothOneOrNone) {
    const auto both = parseAs<msg::TeamNamesReply>("(ok team_names (team l TeamA) (team r TeamB))");
    EXPECT_EQ(both.left, "TeamA");
    EXPECT_EQ(both.right, "TeamB");
    const auto one = parseAs<msg::TeamNamesReply>("(ok team_names (team l TeamA))");
    EXPECT_EQ(one.left, "TeamA");
    EXPECT_EQ(one.right, "");
    EXPECT_TRUE(parseAs<msg::TeamNamesReply>("(ok team_names)").left.empty());
    EXPECT_FALSE(parseServerMessage("(ok team_names (team x A))"));
}

TEST(ChangePlayerType, ThreeForms) {
    const auto mate = parseAs<msg::ChangePlayerTypeMessage>("(change_player_type 2 1)");
    EXPECT_EQ(mate.unum, 2);
    EXPECT_EQ(mate.type, 1);
    EXPECT_FALSE(mate.goalie);
    const auto opp = parseAs<msg::ChangePlayerTypeMessage>("(change_player_type 2)");
    EXPECT_EQ(opp.unum, 2);
    EXPECT_FALSE(opp.type);
    const auto g = parseAs<msg::ChangePlayerTypeMessage>("(change_player_type r 5 goalie)");
    EXPECT_EQ(g.side, msg::Side::Right);
    EXPECT_EQ(g.unum, 5);
    EXPECT_TRUE(g.goalie);
    EXPECT_FALSE(parseServerMessage("(change_player_type 2 -1)"));
    EXPECT_FALSE(parseServerMessage("(change_player_type l 5 keeper)"));
}

TEST(ScoreThink, Forms) {
    const auto s = parseAs<msg::ScoreMessage>("(score 5 1 2)");
    EXPECT_EQ(s.time, 5);
    EXPECT_EQ(s.our, 1);
    EXPECT_EQ(s.their, 2);
    parseAs<msg::ThinkMessage>("(think)");
    EXPECT_EQ(parseError("(think 1)").offset, 7u);
}

// ---- see ---------------------------------------------------------------------------------

TEST(See, ReferenceExample) {
    const auto see = parseAs<msg::SeeMessage>(
        R"((see 7 ((f c) 0.5 -30 0 0) ((f c b) 34.1 59) ((f r t) 62.7 -63) ((b) 14.7 -29 1.764 0.1) ((p "TeamB" 1) 20.5 -30 0 0 -30 -30) ((l r) 60.9 60)))");
    EXPECT_EQ(see.time, 7);
    ASSERT_EQ(see.landmarks.size(), 3u);
    EXPECT_EQ(see.landmarks[0].index, field::landmarkIndex("f c"));
    EXPECT_EQ(see.landmarks[0].dist_m, 0.5);
    EXPECT_EQ(see.landmarks[0].dir_deg, -30.0);
    EXPECT_EQ(see.landmarks[0].dist_chg_m, 0.0);
    EXPECT_EQ(see.landmarks[1].index, field::landmarkIndex("f c b"));
    EXPECT_FALSE(see.landmarks[1].dist_chg_m);
    ASSERT_TRUE(see.ball);
    EXPECT_FALSE(see.ball->close);
    EXPECT_EQ(see.ball->dist_m, 14.7);
    EXPECT_EQ(see.ball->dist_chg_m, 1.764);
    EXPECT_EQ(see.ball->dir_chg_deg, 0.1);
    ASSERT_EQ(see.players.size(), 1u);
    const auto& p = see.players[0];
    EXPECT_EQ(p.team, "TeamB");
    EXPECT_EQ(p.unum, 1);
    EXPECT_FALSE(p.goalie);
    EXPECT_EQ(p.body_dir_deg, -30.0);
    EXPECT_EQ(p.head_dir_deg, -30.0);
    EXPECT_FALSE(p.point_dir_deg);
    ASSERT_EQ(see.lines.size(), 1u);
    EXPECT_EQ(see.lines[0].line, field::LineId::Right);
    EXPECT_EQ(see.lines[0].dist_m, 60.9);
    EXPECT_EQ(see.objectCount(), 6u);
}

TEST(See, PlayerVariantsAndCloseObjects) {
    const auto see = parseAs<msg::SeeMessage>(
        R"((see 3 ((p "TeamA") 49.4 6) ((G) 2.5 180) ((p "TeamA" 1 goalie) 10 -41 0 0 -180 -180) ((p "TeamB" 1) 10 -41 0 0 180 180 -179 t) ((p "TeamB" 1) 6.7 -18 -0 -0 -29 -29) ((p "TeamB" 2) 6 12 40 k) ((p) 80 3) ((P) 1.2 170) ((B) 2 -170) ((F) 1 90) ((f g l t) 3 4)))");
    ASSERT_EQ(see.players.size(), 7u);
    EXPECT_EQ(see.players[0].team, "TeamA");
    EXPECT_EQ(see.players[0].unum, 0);
    EXPECT_TRUE(see.players[1].goalie);
    EXPECT_EQ(see.players[1].unum, 1);
    EXPECT_EQ(see.players[2].point_dir_deg, -179.0);
    EXPECT_TRUE(see.players[2].tackling);
    EXPECT_FALSE(see.players[2].kicking);
    EXPECT_TRUE(std::signbit(*see.players[3].dist_chg_m));  // "-0" kept
    EXPECT_EQ(see.players[4].point_dir_deg, 40.0);  // (NAME DIST DIR POINTDIR k)
    EXPECT_TRUE(see.players[4].kicking);
    EXPECT_FALSE(see.players[4].body_dir_deg);
    EXPECT_TRUE(see.players[5].team.empty());
    EXPECT_TRUE(see.players[6].close);
    ASSERT_TRUE(see.ball);
    EXPECT_TRUE(see.ball->close);
    ASSERT_EQ(see.close_landmarks.size(), 2u);
    EXPECT_TRUE(see.close_landmarks[0].goal);
    EXPECT_FALSE(see.close_landmarks[1].goal);
    EXPECT_EQ(see.landmarks.at(0).index, field::landmarkIndex("f g l t"));
    EXPECT_EQ(see.objectCount(), 11u);
}

TEST(See, LowQualityFormsOfOldProtocols) {
    const auto see = parseAs<msg::SeeMessage>("(see 1 ((f c) 30) ((b) -10) ((p \"A\" 2) 5) ((l l) 80))");
    EXPECT_FALSE(see.landmarks[0].dist_m);
    EXPECT_EQ(see.landmarks[0].dir_deg, 30.0);
    EXPECT_FALSE(see.ball->dist_m);
    EXPECT_FALSE(see.players[0].dist_m);
    EXPECT_FALSE(see.lines[0].dist_m);
}

TEST(See, EveryLandmarkNameResolves) {
    std::string text = "(see 0";
    for (const auto& l : field::landmarks()) text += " ((" + std::string(l.name) + ") 10 0)";
    text += ")";
    const auto see = parseAs<msg::SeeMessage>(text);
    ASSERT_EQ(see.landmarks.size(), static_cast<size_t>(field::kLandmarkCount));
    for (int i = 0; i < field::kLandmarkCount; ++i) EXPECT_EQ(see.landmarks[i].index, i);
}

TEST(See, ErrorsPointAtTheObject) {
    const std::string unknown = "(see 1 ((f c) 1 2) ((f x y) 1 2))";
    EXPECT_EQ(parseError(unknown).offset, unknown.find("(f x y)"));
    const std::string three = "(see 1 ((b) 1 2 3))";
    EXPECT_EQ(parseError(three).offset, 7u);
    const std::string flag = "(see 1 ((p \"A\" 1) 1 2 x))";
    EXPECT_EQ(parseError(flag).offset, flag.find('x'));
    const std::string unum = "(see 1 ((p \"A\" 12) 1 2))";
    EXPECT_EQ(parseError(unum).offset, unum.find("12"));
    EXPECT_FALSE(parseServerMessage("(see 1 ((b) 1 2) ((b) 1 2))"));
    EXPECT_FALSE(parseServerMessage("(see 1 (b 1 2))"));
    EXPECT_FALSE(parseServerMessage("(see x)"));
    EXPECT_FALSE(parseServerMessage("(see 1 ((l q) 1 2))"));
    EXPECT_FALSE(parseServerMessage("(see 1 ((b) nan 2))"));
}

// ---- sense_body ----------------------------------------------------------------------------

constexpr const char* kSenseBody19 =
    "(sense_body 6 (view_mode high wide) (stamina 8000 0.875019 130600) (speed 0 -29) "
    "(head_angle 29) (kick 1) (dash 0) (turn 0) (say 0) (turn_neck 1) (catch 0) (move 1) "
    "(change_view 1) (change_focus 1) (arm (movable 4) (expires 19) (target 10 0) (count 1)) "
    "(focus (target l 1) (count 1)) (tackle (expires 0) (count 0)) (collision none) "
    "(foul (charged 0) (card none)) (focus_point 10 20))";

TEST(SenseBody, ReferenceExample) {
    const auto b = parseAs<msg::SenseBodyMessage>(kSenseBody19);
    EXPECT_EQ(b.time, 6);
    EXPECT_EQ(b.view_quality, msg::ViewQuality::High);
    EXPECT_EQ(b.view_width, msg::ViewWidth::Wide);
    EXPECT_EQ(b.stamina, 8000.0);
    EXPECT_EQ(b.effort, 0.875019);
    EXPECT_EQ(b.capacity, 130600.0);
    EXPECT_EQ(b.speed_m_per_cycle, 0.0);
    EXPECT_EQ(b.speed_dir_deg, -29.0);
    EXPECT_EQ(b.head_angle_deg, 29.0);
    EXPECT_EQ(b.kick_count, 1);
    EXPECT_EQ(b.turn_neck_count, 1);
    EXPECT_EQ(b.move_count, 1);
    EXPECT_EQ(b.change_view_count, 1);
    EXPECT_EQ(b.change_focus_count, 1);
    EXPECT_EQ(b.arm.movable_cycles, 4);
    EXPECT_EQ(b.arm.expires_cycles, 19);
    EXPECT_EQ(b.arm.target_dist_m, 10.0);
    EXPECT_EQ(b.arm.count, 1);
    EXPECT_EQ(b.focus_side, msg::Side::Left);
    EXPECT_EQ(b.focus_unum, 1);
    EXPECT_EQ(b.focus_count, 1);
    EXPECT_FALSE(b.collision_ball || b.collision_player || b.collision_post);
    EXPECT_EQ(b.card, msg::Card::None);
    EXPECT_EQ(b.focus_point_dist_m, 10.0);
    EXPECT_EQ(b.focus_point_dir_deg, 20.0);
}

TEST(SenseBody, Protocol17HasNoFocusPointNorChangeFocus) {
    const auto b = parseAs<msg::SenseBodyMessage>(
        "(sense_body 9 (view_mode low narrow) (stamina 7000 0.9 120000) (speed 0.5 10) "
        "(head_angle -90) (kick 0) (dash 3) (turn 1) (say 2) (turn_neck 0) (catch 0) (move 0) "
        "(change_view 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) "
        "(focus (target none) (count 0)) (tackle (expires 5) (count 1)) "
        "(collision (ball) (post)) (foul (charged 3) (card yellow)))");
    EXPECT_EQ(b.view_quality, msg::ViewQuality::Low);
    EXPECT_EQ(b.view_width, msg::ViewWidth::Narrow);
    EXPECT_FALSE(b.change_focus_count);
    EXPECT_FALSE(b.focus_point_dist_m);
    EXPECT_FALSE(b.focus_side);
    EXPECT_EQ(b.tackle_expires_cycles, 5);
    EXPECT_TRUE(b.collision_ball);
    EXPECT_FALSE(b.collision_player);
    EXPECT_TRUE(b.collision_post);
    EXPECT_EQ(b.foul_charged_cycles, 3);
    EXPECT_EQ(b.card, msg::Card::Yellow);
}

TEST(SenseBody, MissingOrMalformedEntries) {
    std::string no_stamina = kSenseBody19;
    no_stamina.replace(no_stamina.find("(stamina"), std::string("(stamina 8000 0.875019 130600) ").size(), "");
    const auto e = parseError(no_stamina);
    EXPECT_NE(e.message.find("stamina"), std::string::npos);
    EXPECT_EQ(e.offset, no_stamina.size() - 1);
    std::string bad_card = kSenseBody19;
    bad_card.replace(bad_card.find("card none"), 9, "card blue");
    EXPECT_EQ(parseError(bad_card).offset, bad_card.find("blue"));
    std::string bad_view = kSenseBody19;
    bad_view.replace(bad_view.find("wide"), 4, "huge");
    EXPECT_EQ(parseError(bad_view).offset, bad_view.find("huge"));
    // A newer server's extra entry is skipped.
    std::string extra = kSenseBody19;
    extra.insert(extra.size() - 1, " (new_thing 1 2)");
    parseAs<msg::SenseBodyMessage>(extra);
}

// ---- hear ------------------------------------------------------------------------------------

TEST(Hear, RefereePlayModesAndEvents) {
    const auto k = parseAs<msg::HearMessage>("(hear 0 referee kick_off_l)");
    EXPECT_EQ(k.sender, msg::HearSender::Referee);
    ASSERT_TRUE(k.referee);
    EXPECT_EQ(k.referee->event, msg::RefereeEvent::PlayMode);
    EXPECT_EQ(k.referee->play_mode, PlayMode::KickOff_L);
    const auto g = parseAs<msg::HearMessage>("(hear 120 referee goal_r_2)");
    EXPECT_EQ(g.referee->event, msg::RefereeEvent::Goal);
    EXPECT_EQ(g.referee->side, msg::Side::Right);
    EXPECT_EQ(g.referee->number, 2);
    const auto y = parseAs<msg::HearMessage>("(hear 30 referee yellow_card_l_5)");
    EXPECT_EQ(y.referee->event, msg::RefereeEvent::YellowCard);
    EXPECT_EQ(y.referee->number, 5);
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 3 referee goalie_catch_ball_l)").referee->event,
              msg::RefereeEvent::GoalieCatchBall);
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 3 referee foul_charge_r)").referee->play_mode,
              PlayMode::FoulCharge_R);
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 3 referee foul_r)").referee->event,
              msg::RefereeEvent::Foul);
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 3000 referee half_time)").referee->event,
              msg::RefereeEvent::HalfTime);
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 6000 referee time_up)").referee->event,
              msg::RefereeEvent::TimeUp);
    const auto t = parseAs<msg::HearMessage>("(hear 0 referee training Keepaway 1)");
    EXPECT_EQ(t.referee->event, msg::RefereeEvent::Training);
    EXPECT_EQ(t.message, "training Keepaway 1");
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 0 referee goal_l)").referee->play_mode,
              PlayMode::AfterGoal_L);
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 0 referee goal_l_x)").referee->event,
              msg::RefereeEvent::Other);
}

TEST(Hear, PlayersSelfAndCoaches) {
    const auto self = parseAs<msg::HearMessage>("(hear 3 self \"hello\")");
    EXPECT_EQ(self.sender, msg::HearSender::Self);
    EXPECT_EQ(self.message, "hello");
    EXPECT_TRUE(self.quoted);
    const auto mate = parseAs<msg::HearMessage>("(hear 3 5 our 2 \"hello (x)\")");
    EXPECT_EQ(mate.sender, msg::HearSender::Teammate);
    EXPECT_EQ(mate.dir_deg, 5.0);
    EXPECT_EQ(mate.unum, 2);
    EXPECT_EQ(mate.message, "hello (x)");
    const auto opp = parseAs<msg::HearMessage>("(hear 3 -166 opp \"hello\")");
    EXPECT_EQ(opp.sender, msg::HearSender::Opponent);
    EXPECT_EQ(opp.dir_deg, -166.0);
    const auto pm = parseAs<msg::HearMessage>("(hear 3 our 7)");
    EXPECT_TRUE(pm.partial);
    EXPECT_EQ(pm.sender, msg::HearSender::Teammate);
    EXPECT_EQ(pm.unum, 7);
    const auto po = parseAs<msg::HearMessage>("(hear 3 opp)");
    EXPECT_TRUE(po.partial);
    EXPECT_EQ(po.sender, msg::HearSender::Opponent);
    const auto coach = parseAs<msg::HearMessage>("(hear 3 coach \"go\")");
    EXPECT_EQ(coach.sender, msg::HearSender::Trainer);
    const auto olc = parseAs<msg::HearMessage>("(hear 3 online_coach_right \"freeform\")");
    EXPECT_EQ(olc.sender, msg::HearSender::OnlineCoachRight);
    EXPECT_FALSE(olc.clang);
    const auto clang =
        parseAs<msg::HearMessage>("(hear 5 online_coach_left (info (6000 (true) (do our {2} (pos (rec (pt -10 -10) (pt 0 0)))))))");
    EXPECT_EQ(clang.sender, msg::HearSender::OnlineCoachLeft);
    EXPECT_TRUE(clang.clang);
    EXPECT_EQ(clang.message, "(info (6000 (true) (do our {2} (pos (rec (pt -10 -10) (pt 0 0))))))");
    EXPECT_TRUE(parseAs<msg::HearMessage>("(hear 5 online_coach_left (unsupp))").clang);
}

TEST(Hear, OldProtocolUnquoted) {
    const auto v3 = parseAs<msg::HearMessage>("(hear 7 78 hello)");
    EXPECT_EQ(v3.sender, msg::HearSender::Player);
    EXPECT_EQ(v3.dir_deg, 78.0);
    EXPECT_EQ(v3.message, "hello");
    EXPECT_FALSE(v3.quoted);
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 7 -3 hello world)").message, "hello world");
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 7 -3 opp)").message, "opp");
    EXPECT_EQ(parseAs<msg::HearMessage>("(hear 7 self hi there)").message, "hi there");
    const auto v7 = parseAs<msg::HearMessage>("(hear 7 12 \"quoted\")");
    EXPECT_EQ(v7.sender, msg::HearSender::Player);
    EXPECT_TRUE(v7.quoted);
}

TEST(Hear, TrainerForms) {
    const auto ref = parseAs<msg::HearMessage>("(hear referee 23 play_on)");
    EXPECT_TRUE(ref.trainer_form);
    EXPECT_EQ(ref.time, 23);
    EXPECT_EQ(ref.referee->play_mode, PlayMode::PlayOn);
    const auto p = parseAs<msg::HearMessage>("(hear 3 (p \"TeamL\" 2) \"hello\")");
    EXPECT_TRUE(p.trainer_form);
    EXPECT_EQ(p.sender, msg::HearSender::Player);
    EXPECT_EQ(p.team, "TeamL");
    EXPECT_EQ(p.unum, 2);
    EXPECT_EQ(p.message, "hello");
}

TEST(Hear, Malformed) {
    EXPECT_FALSE(parseServerMessage("(hear)"));
    EXPECT_FALSE(parseServerMessage("(hear 3)"));
    EXPECT_FALSE(parseServerMessage("(hear 3 referee)"));
    EXPECT_FALSE(parseServerMessage("(hear 3 our)"));
    EXPECT_FALSE(parseServerMessage("(hear 3 5 our \"x\")"));
    EXPECT_FALSE(parseServerMessage("(hear 3 opp 5)"));
    EXPECT_FALSE(parseServerMessage("(hear 3 self (x))"));
    EXPECT_FALSE(parseServerMessage("(hear 3 (q \"T\" 2) \"x\")"));
    const std::string two = "(hear 3 self \"a\" \"b\")";
    EXPECT_EQ(parseError(two).offset, two.find("\"b\""));
}

// ---- fullstate -------------------------------------------------------------------------------

constexpr const char* kFullState19 =
    "(fullstate 6 (pmode play_on) (vmode high wide) (count 1 0 0 0 1 1 1 0 1) (arm (movable 4) "
    "(expires 19) (target 10 0) (count 1)) (score 0 0) ((b) 11.7924 0.260742 1.93455 0.0204516) "
    "((p l 1 g 0) -45 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)) ((p l 2 1) -0.5 0 0 "
    "0 0 30 10 -1.11022e-16 (focus_point 10 20) (stamina 8000 0.875019 1 130600)) ((p r 1 0) 20 "
    "0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)))";

TEST(FullState, ReferenceExample) {
    const auto f = parseAs<msg::FullStateMessage>(kFullState19);
    EXPECT_EQ(f.time, 6);
    EXPECT_EQ(f.play_mode, PlayMode::PlayOn);
    EXPECT_FALSE(f.goalie_catch_ball);
    EXPECT_EQ(f.view_width, msg::ViewWidth::Wide);
    EXPECT_EQ(f.kick_count, 1);
    EXPECT_EQ(f.move_count, 1);
    EXPECT_EQ(f.change_focus_count, 1);
    EXPECT_EQ(f.arm.expires_cycles, 19);
    EXPECT_EQ(f.ball.x_m, 11.7924);
    EXPECT_EQ(f.ball.vy_m_per_cycle, 0.0204516);
    ASSERT_EQ(f.players.size(), 3u);
    EXPECT_TRUE(f.players[0].goalie);
    EXPECT_EQ(f.players[0].type, 0);
    EXPECT_EQ(f.players[0].x_m, -45.0);
    EXPECT_FALSE(f.players[0].arm_dist_m);
    const auto& p2 = f.players[1];
    EXPECT_EQ(p2.unum, 2);
    EXPECT_EQ(p2.type, 1);
    EXPECT_EQ(p2.neck_deg, 30.0);
    EXPECT_EQ(p2.arm_dist_m, 10.0);
    EXPECT_EQ(p2.arm_dir_rad, -1.11022e-16);
    EXPECT_EQ(p2.focus_point_dist_m, 10.0);
    EXPECT_EQ(p2.focus_point_dir_deg, 20.0);
    EXPECT_EQ(p2.effort, 0.875019);
    EXPECT_EQ(p2.capacity, 130600.0);
    EXPECT_EQ(f.players[2].side, msg::Side::Right);
}

TEST(FullState, GoalieCatchFlagsAndProtocol17) {
    const auto f = parseAs<msg::FullStateMessage>(
        "(fullstate 12 (pmode goalie_catch_ball_r) (vmode high normal) (count 0 0 0 0 0 0 0 0) "
        "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 1 2) ((b) 0 0 0 0) "
        "((p l 3 0) 1 2 3 4 5 6 (stamina 100 0.5 0.6 1000) t y) ((p r 1 g 2) 0 0 0 0 0 0 "
        "(stamina 1 1 1 1) f) ((p r 2 4) 0 0 0 0 0 0 (stamina 1 1 1 1) k r))");
    EXPECT_EQ(f.play_mode, PlayMode::FreeKick_R);
    EXPECT_TRUE(f.goalie_catch_ball);
    EXPECT_FALSE(f.change_focus_count);
    EXPECT_EQ(f.score_our, 1);
    EXPECT_EQ(f.score_their, 2);
    EXPECT_TRUE(f.players[0].tackling);
    EXPECT_TRUE(f.players[0].yellow_card);
    EXPECT_FALSE(f.players[0].focus_point_dist_m);
    EXPECT_TRUE(f.players[1].goalie);
    EXPECT_EQ(f.players[1].type, 2);
    EXPECT_TRUE(f.players[1].foul_charged);
    EXPECT_TRUE(f.players[2].kicking);
    EXPECT_TRUE(f.players[2].red_card);
}

TEST(FullState, Malformed) {
    std::string no_ball = kFullState19;
    no_ball.replace(no_ball.find("((b)"), std::string("((b) 11.7924 0.260742 1.93455 0.0204516) ").size(), "");
    EXPECT_NE(parseError(no_ball).message.find("(b)"), std::string::npos);
    std::string bad_flag = kFullState19;
    bad_flag.insert(bad_flag.rfind("))"), " z");
    EXPECT_EQ(parseError(bad_flag).offset, bad_flag.rfind('z'));
    std::string bad_mode = kFullState19;
    bad_mode.replace(bad_mode.find("play_on"), 7, "play_xx");
    EXPECT_EQ(parseError(bad_mode).offset, bad_mode.find("play_xx"));
}

// ---- trainer: see_global / look -------------------------------------------------------------

TEST(GlobalView, SeeGlobalAndLook) {
    const auto look = parseAs<msg::LookReply>(
        R"((ok look 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p "TeamA" 1 goalie) -50 0 0 0 0 0) ((p "TeamA" 2) -0.5 5 0 0 0 0) ((p "TeamB" 1) 6.68217 6.68217 0 0 0 0)))");
    const auto& v = look.view;
    EXPECT_EQ(v.time, 0);
    ASSERT_EQ(v.goals.size(), 2u);
    EXPECT_EQ(v.goals[0].side, msg::Side::Right);
    EXPECT_EQ(v.goals[1].x_m, -52.5);
    ASSERT_TRUE(v.ball);
    ASSERT_EQ(v.players.size(), 3u);
    EXPECT_TRUE(v.players[0].goalie);
    EXPECT_EQ(v.players[2].team, "TeamB");
    EXPECT_EQ(v.players[2].x_m, 6.68217);
    const auto sg = parseAs<msg::SeeGlobalMessage>(
        R"((see_global 31 ((g r) 52.5 0) ((b) 1 2 0.5 -0.5) ((p "TeamL" 2) 10 5 0 0 180 0 45 k y)))");
    EXPECT_EQ(sg.view.time, 31);
    EXPECT_EQ(sg.view.players[0].body_deg, 180.0);
    EXPECT_EQ(sg.view.players[0].point_dir_deg, 45.0);
    EXPECT_TRUE(sg.view.players[0].kicking);
    EXPECT_TRUE(sg.view.players[0].yellow_card);
    EXPECT_FALSE(parseServerMessage("(see_global 1 ((g x) 1 2))"));
    EXPECT_FALSE(parseServerMessage("(see_global 1 ((p \"A\" 1) 1 2 3))"));
}

// ---- dispatcher --------------------------------------------------------------------------------

TEST(Dispatcher, DatagramRules) {
    EXPECT_TRUE(parseServerMessage(std::string("(think)\0", 8)));  // NUL-terminated
    EXPECT_EQ(parseError("").message, "empty message");
    EXPECT_EQ(parseError("(think)(think)").offset, 7u);
    const auto unknown = parseError("(frobnicate 1)");
    EXPECT_EQ(unknown.offset, 0u);
    EXPECT_NE(unknown.message.find("frobnicate"), std::string::npos);
    EXPECT_FALSE(parseServerMessage("((see) 1)"));
    EXPECT_FALSE(parseServerMessage("()"));
    EXPECT_EQ(parseError("(see 1 ((b) 1 2)").offset, 16u);  // unterminated: from the reader
}

TEST(Dispatcher, ParameterMessages) {
    const auto sp = parseAs<msg::ServerParamMessage>("(server_param (ball_decay 0.9)(port 16000))");
    EXPECT_DOUBLE_EQ(sp.params.ball_decay, 0.9);
    EXPECT_EQ(sp.params.port, 16000);
    const auto pp = parseAs<msg::PlayerParamMessage>("(player_param (random_seed 7))");
    EXPECT_EQ(pp.params.random_seed, 7);
    const auto pt = parseAs<msg::PlayerTypeMessage>("(player_type (id 3)(player_decay 0.306834))");
    EXPECT_EQ(pt.type.id, 3);
    EXPECT_DOUBLE_EQ(pt.type.player_decay, 0.306834);
}

}  // namespace
}  // namespace fuzzball::core
