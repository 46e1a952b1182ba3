// Player and trainer command parser / builder: round trips, the per-datagram error rules
// and hostile input.
#include <gtest/gtest.h>

#include <random>

#include "core/commands/player_command.hpp"
#include "core/commands/trainer_command.hpp"

namespace fuzzball::core {
namespace {

TEST(ServerCommandParser, RoundTripsEveryPlayerCommand) {
    const std::vector<std::string> texts = {
        "(dash 100)", "(dash 80.5 -45)", "(dash (l 100 0) (r 50 30))", "(dash (r 10 0))",
        "(dash (r 10 0) (l 20 5))", "(turn 30)", "(turn_neck -90)", "(kick 100 0)",
        "(long_kick 50 10)", "(catch 45)", "(move -10 5.25)", "(tackle 90)", "(tackle 0 on)",
        "(tackle -30 off)", "(say \"hello (x)\")", "(say hello)", "(change_view wide)",
        "(change_view narrow high)", "(change_view normal low)", "(change_focus 5 -10)",
        "(pointto 10 30)", "(pointto off)", "(attentionto our 2)", "(attentionto TeamB 11)",
        "(attentionto off)", "(sense_body)", "(score)", "(bye)", "(done)", "(synch_see)",
        "(gaussian_see)", "(compression 0)", "(clang (ver 7 8))", "(ear (on))",
        "(ear (off opp))", "(ear (on our partial))", "(ear (off TeamA complete))"};
    for (const std::string& t : texts) {
        const ParsedCommands p = parsePlayerCommands(t);
        ASSERT_FALSE(p.error) << t << ": " << p.error->describe();
        ASSERT_EQ(p.commands.size(), 1u) << t;
        EXPECT_EQ(toString(p.commands[0]), t);
        const ParsedCommands again = parsePlayerCommands(toString(p.commands[0]));
        ASSERT_EQ(again.commands.size(), 1u);
        EXPECT_EQ(toString(again.commands[0]), t);
    }
}

TEST(ServerCommandParser, NumbersRoundTripExactly) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1000.0, 1000.0);
    for (int i = 0; i < 200; ++i) {
        const cmd::Kick k{u(rng), u(rng)};
        const ParsedCommands p = parsePlayerCommands(toString(PlayerCommand(k)));
        ASSERT_EQ(p.commands.size(), 1u);
        const auto& back = std::get<cmd::Kick>(p.commands[0]);
        EXPECT_EQ(back.power, k.power);
        EXPECT_EQ(back.dir, k.dir);
    }
}

TEST(ServerCommandParser, ExecutesCommandsBeforeTheBadOne) {
    const std::string d = "(turn_neck 30)(change_view wide)(dash abc)(turn 10)";
    const ParsedCommands p = parsePlayerCommands(d);
    ASSERT_EQ(p.commands.size(), 2u);
    ASSERT_TRUE(p.error);
    EXPECT_EQ(p.error->offset, d.find("abc"));
}

TEST(ServerCommandParser, UnquotedSayConsumesTheRest) {
    const ParsedCommands p = parsePlayerCommands("(dash 10)(say hello (world) 1)");
    ASSERT_FALSE(p.error);
    ASSERT_EQ(p.commands.size(), 2u);
    EXPECT_EQ(std::get<cmd::Say>(p.commands[1]).message, "hello (world) 1");
}

TEST(ServerCommandParser, RejectsHostileInputWithOffsets) {
    struct Case {
        std::string text;
        size_t commands;
    };
    const std::vector<Case> cases = {
        {"(dash 100", 0}, {"(dash 1e999)", 0}, {"(dash nan)", 0}, {"(turn inf)", 0},
        {"(dash 100)))", 1}, {"garbage", 0}, {std::string(200, '('), 0},
        {"(kick 1 2 3)", 0}, {"(move 1)", 0}, {"(dash (l 1) (r 2 3))", 0},
        {"(change_view huge)", 0}, {"(say \"unterminated)", 0}, {"(xyzzy)", 0},
        {"(attentionto our x)", 0}, {"(ear on)", 0}, {"(dash 1)\x01\x02", 1}};
    for (const Case& c : cases) {
        const ParsedCommands p = parsePlayerCommands(c.text);
        EXPECT_TRUE(p.error) << c.text;
        EXPECT_EQ(p.commands.size(), c.commands) << c.text;
        if (p.error && p.error->offset != Error::npos) {
            EXPECT_LE(p.error->offset, c.text.size());
        }
    }
}

TEST(ServerCommandParser, RandomBytesNeverCrash) {
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> byte(0, 255), len(0, 300);
    const std::string alphabet = "()\" .-+0123456789eabcdlrsaytkvwnohf";
    std::uniform_int_distribution<size_t> pick(0, alphabet.size() - 1);
    for (int i = 0; i < 3000; ++i) {
        std::string s;
        const int n = len(rng);
        for (int k = 0; k < n; ++k)
            s += (i % 2) ? static_cast<char>(byte(rng)) : alphabet[pick(rng)];
        const ParsedCommands p = parsePlayerCommands(s);
        for (const PlayerCommand& c : p.commands) EXPECT_FALSE(toString(c).empty());
        (void)parseTrainerCommands(s);
    }
}

TEST(ServerCommandParser, TrainerCommands) {
    const std::vector<std::string> texts = {
        "(init (version 19))", "(start)", "(change_mode play_on)", "(move (ball) 0 -25)",
        "(move (ball) 1 2 0)", "(move (ball) -5 0 0 -1 0.5)", "(move (player TeamL 1) -10 0)",
        "(move (player TeamL 2) -10 10 90 0.5 0)", "(look)", "(team_names)", "(recover)",
        "(check_ball)", "(ear on)", "(eye off)", "(change_player_type TeamL 2 3)", "(done)"};
    for (const std::string& t : texts) {
        const ParsedTrainerCommands p = parseTrainerCommands(t);
        ASSERT_FALSE(p.error) << t;
        ASSERT_EQ(p.commands.size(), 1u);
        EXPECT_EQ(toString(p.commands[0]), t);
    }
    // four numbers for the ball are an error (reference 9), unknown heads are unknown_command
    auto bad = parseTrainerCommands("(move (ball) 1 2 3 4)");
    ASSERT_TRUE(bad.error);
    EXPECT_FALSE(bad.error->unknown_command);
    auto unknown = parseTrainerCommands("(dash 100)");
    ASSERT_TRUE(unknown.error);
    EXPECT_TRUE(unknown.error->unknown_command);
}

}  // namespace
}  // namespace fuzzball::core
