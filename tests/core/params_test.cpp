// Tests of core/params.hpp: setServerParam / setPlayerParam errors, and the byte-for-byte
// round trip of every server_param / player_param / player_type line recorded from the real
// server (client logs and game.rcg).
#include "core/params.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/messages/server_message.hpp"
#include "tests/core/shared_data.hpp"

namespace fuzzball::core {
namespace {

TEST(Params, DefaultsAreV19) {
    const ServerParams sp;
    EXPECT_DOUBLE_EQ(sp.ball_size, 0.085);
    EXPECT_DOUBLE_EQ(sp.player_size, 0.3);
    EXPECT_DOUBLE_EQ(sp.kickableArea(), 0.3 + 0.7 + 0.085);
    EXPECT_EQ(sp.halfTimeCycles(), 3000);
    const PlayerType t = defaultPlayerType(sp);
    EXPECT_EQ(t.id, 0);
    EXPECT_DOUBLE_EQ(t.player_speed_max, sp.player_speed_max);
}

// Top speed: type 0 reaches 100 * 0.006 * 1 / (1 - 0.4) = 1.0 m/cycle, under its 1.05 cap; a
// type whose dashes would carry it past its cap stops at the cap. The fastest of a list is
// the one with the highest top speed, the first of equals.
TEST(Params, TerminalSpeedAndTheFastestType) {
    const ServerParams sp;
    PlayerType slow = defaultPlayerType(sp);
    EXPECT_NEAR(slow.terminalSpeed(sp.max_dash_power), 1.0, 1e-12);
    EXPECT_NEAR(slow.terminalSpeed(45.0), 0.45, 1e-12);
    PlayerType capped = slow;
    capped.id = 1;
    capped.dash_power_rate = 0.008;  // 1.33 uncapped
    EXPECT_NEAR(capped.terminalSpeed(sp.max_dash_power), 1.05, 1e-12);
    PlayerType same = capped;
    same.id = 2;
    const std::vector<PlayerType> types{slow, capped, same};
    ASSERT_NE(fastestType(types, sp), nullptr);
    EXPECT_EQ(fastestType(types, sp)->id, 1);
    EXPECT_EQ(fastestType({}, sp), nullptr);
}

TEST(Params, SetServerParamByName) {
    ServerParams sp;
    ASSERT_TRUE(setServerParam(sp, "synch_mode", "true"));
    EXPECT_TRUE(sp.synch_mode);
    ASSERT_TRUE(setServerParam(sp, "synch_mode", "0"));
    EXPECT_FALSE(sp.synch_mode);
    ASSERT_TRUE(setServerParam(sp, "port", "16000"));
    EXPECT_EQ(sp.port, 16000);
    ASSERT_TRUE(setServerParam(sp, "ball_decay", "0.9"));
    EXPECT_DOUBLE_EQ(sp.ball_decay, 0.9);
    ASSERT_TRUE(setServerParam(sp, "game_log_fixed_name", "\"game\""));
    EXPECT_EQ(sp.game_log_fixed_name, "game");
    ASSERT_TRUE(setServerParam(sp, "game_log_dir", "/tmp/x"));
    EXPECT_EQ(sp.game_log_dir, "/tmp/x");
    EXPECT_EQ(serverParamText(sp, "game_log_dir"), "\"/tmp/x\"");
    EXPECT_EQ(serverParamText(sp, "synch_mode"), "0");
}

TEST(Params, SetServerParamErrorsNameTheParameter) {
    ServerParams sp;
    const ServerParams before;
    auto unknown = setServerParam(sp, "no_such_param", "1");
    ASSERT_FALSE(unknown);
    EXPECT_NE(unknown.error().message.find("server::no_such_param"), std::string::npos);
    struct Bad {
        const char* name;
        const char* value;
    };
    for (const Bad& b : {Bad{"synch_mode", "maybe"}, Bad{"port", "1.5"}, Bad{"port", "abc"},
                         Bad{"port", "1e12"}, Bad{"port", "3e36"}, Bad{"port", "-1e300"}, Bad{"ball_decay", "nan"}, Bad{"ball_decay", "inf"},
                         Bad{"ball_decay", ""}, Bad{"ball_decay", "0.9x"}}) {
        auto r = setServerParam(sp, b.name, b.value);
        ASSERT_FALSE(r) << b.name << "=" << b.value;
        EXPECT_NE(r.error().message.find(b.name), std::string::npos) << r.error().message;
    }
    EXPECT_EQ(sp.port, before.port);  // failed sets leave the value alone
    EXPECT_DOUBLE_EQ(sp.ball_decay, before.ball_decay);
    PlayerParams pp;
    auto bad = setPlayerParam(pp, "random_seed", "x");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("random_seed"), std::string::npos);
    auto unknown_pp = setPlayerParam(pp, "nope", "1");
    ASSERT_FALSE(unknown_pp);
    EXPECT_NE(unknown_pp.error().message.find("player::nope"), std::string::npos);
}

TEST(Params, MalformedParameterMessagesGiveOffsets) {
    auto doc = SexpDocument::parse("(server_param (ball_decay 0.9)(port x))");
    ASSERT_TRUE(doc);
    auto r = parseServerParams(doc->roots()[0]);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().offset, 36u);  // the 'x'
    auto doc2 = SexpDocument::parse("(player_type (player_speed_max 1))");
    ASSERT_TRUE(doc2);
    EXPECT_FALSE(parsePlayerType(doc2->roots()[0]));  // no id
    auto doc3 = SexpDocument::parse("(server_param ball_decay)");
    ASSERT_TRUE(doc3);
    auto r3 = parseServerParams(doc3->roots()[0]);
    ASSERT_FALSE(r3);
    EXPECT_EQ(r3.error().offset, 14u);
}

// Every recorded parameter line, parsed and printed again, is the same bytes.
TEST(Params, RecordedLinesRoundTripByteForByte) {
    FUZZBALL_REQUIRE_SHARED(shared);
    std::set<std::string> lines_client, lines_rcg;
    for (const auto& dir : test::scenarioDirs(shared)) {
        for (const auto& file : test::filesWithExtension(dir, ".log")) {
            for (const auto& l : test::readLog(file, nullptr)) {
                if (l.recv && (l.message.rfind("(server_param", 0) == 0 ||
                               l.message.rfind("(player_param", 0) == 0 ||
                               l.message.rfind("(player_type", 0) == 0)) {
                    lines_client.insert(l.message);
                }
            }
        }
        const auto rcg = dir / "game.rcg";
        if (!std::filesystem::exists(rcg)) continue;
        std::istringstream in(test::readFile(rcg));
        for (std::string line; std::getline(in, line);) {
            if (line.rfind("(server_param", 0) == 0 || line.rfind("(player_param", 0) == 0 ||
                line.rfind("(player_type", 0) == 0) {
                lines_rcg.insert(line);
            }
        }
    }
    ASSERT_FALSE(lines_client.empty());
    ASSERT_FALSE(lines_rcg.empty());
    auto roundTrip = [](const std::string& line, int server_param_version) -> std::string {
        auto doc = SexpDocument::parse(line);
        if (!doc) return "sexp error: " + doc.error().describe();
        const Sexp m = doc->roots()[0];
        if (m.head() == "server_param") {
            auto sp = parseServerParams(m);
            return sp ? serializeServerParams(*sp, server_param_version) : sp.error().describe();
        }
        if (m.head() == "player_param") {
            auto pp = parsePlayerParams(m);
            return pp ? serializePlayerParams(*pp) : pp.error().describe();
        }
        auto t = parsePlayerType(m);
        return t ? serializePlayerType(*t) : t.error().describe();
    };
    for (const auto& line : lines_client) EXPECT_EQ(roundTrip(line, 19), line);
    // The game log holds every parameter, also those never sent to clients (version 999).
    for (const auto& line : lines_rcg) EXPECT_EQ(roundTrip(line, 999), line);
    std::cout << "distinct parameter lines: " << lines_client.size() << " from client logs, "
              << lines_rcg.size() << " from game logs" << std::endl;
}

}  // namespace
}  // namespace fuzzball::core
