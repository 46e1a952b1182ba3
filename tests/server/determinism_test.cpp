// Seeded games that do not depend on timing: the order in which the players' datagrams of a
// cycle arrive does not change the game (SimulationOptions::order_commands), and one random
// draw more for one player does not change the draws of the others (keyed streams,
// server/world/noise.hpp). The same games over UDP with the real binaries:
// tests/scripts/determinism_test.sh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/server/scripted_match.hpp"

namespace fuzzball::server {
namespace {

namespace fs = std::filesystem;

using testing::freshDir;
using testing::loggedGame;

// 300 cycles, every player's commands and says in the game log (record_messages).
SimulationOptions game(const fs::path& dir, bool ordered) {
    SimulationOptions o = loggedGame(dir, 11);
    o.start_time = 1700000000;
    o.order_commands = ordered;
    o.sp.kick_off_wait = 5;
    o.sp.half_time = 15;
    o.sp.nr_extra_halfs = 0;
    o.sp.penalty_shoot_outs = false;
    o.sp.record_messages = true;
    o.sp.text_logging = false;
    o.sp.game_log_fixed = true;
    o.sp.game_log_fixed_name = "game";
    return o;
}

std::vector<std::string> readLines(const std::string& path) {
    std::ifstream f(path);
    std::vector<std::string> v;
    for (std::string l; std::getline(f, l);) v.push_back(l);
    return v;
}

// The game log of a game whose answers arrive in the order drawn from `order` (0: in client order).
std::vector<std::string> play(const fs::path& dir, bool ordered, unsigned order) {
    testing::ScriptedMatch match(game(dir, ordered), "TeamL", "TeamR");
    match.shuffleAnswers(order);
    match.play(2000);
    EXPECT_TRUE(match.sim().gameOver());
    match.sim().finish();
    return readLines(match.sim().gameLogPath());
}

std::string firstDifference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (a[i] != b[i]) return "line " + std::to_string(i) + ":\n" + a[i].substr(0, 300) + "\n" + b[i].substr(0, 300);
    return "lengths " + std::to_string(a.size()) + " and " + std::to_string(b.size());
}

TEST(game_Determinism, ArrivalOrderInsideACycleDoesNotMatter) {
    const fs::path dir = freshDir("arrival");
    const auto in_order = play(dir, true, 0);
    ASSERT_GT(in_order.size(), 300u);
    for (unsigned order : {7u, 8u}) {
        const auto shuffled = play(dir, true, order);
        EXPECT_TRUE(in_order == shuffled) << "answers in order " << order << " changed the game; first difference at "
                                          << firstDifference(in_order, shuffled);
    }
    // Executed on arrival (rcssserver's way) the same shuffle shows in the log at once: the
    // check above would see an order that leaks through.
    EXPECT_FALSE(play(dir, false, 0) == play(dir, false, 7));
    fs::remove_all(dir);
}

// Player l5 changes his view width at step 20 in the second game only: he gets see messages
// at other times, so other numbers are drawn for him. The other 21 players' noise is drawn
// from their own streams: after the next two steps they are exactly where they are in the
// first game (with one sequence of draws for everyone, everyone's noise would have shifted).
TEST(game_Determinism, OneDrawMoreDoesNotShiftTheOthers) {
    const fs::path dir = freshDir("draws");
    SimulationOptions o = game(dir, true);
    o.sp.game_logging = false;
    testing::ScriptedMatch a(o, "TeamL", "TeamR"), b(o, "TeamL", "TeamR");
    b.inject(20, 5, "(change_view narrow)");
    for (int i = 0; i < 22; ++i) {
        a.cycle();
        b.cycle();
    }
    const World& wa = a.sim().world();
    const World& wb = b.sim().world();
    ASSERT_EQ(wa.time, wb.time);
    ASSERT_GT(wa.time, 5);  // in play
    int compared = 0;
    for (size_t i = 0; i < wa.players.size(); ++i) {
        if (i == 4 || !wa.players[i].enabled) continue;  // l5 himself
        const PlayerBody& pa = wa.players[i].body;
        const PlayerBody& pb = wb.players[i].body;
        EXPECT_EQ(pa.pos, pb.pos) << "player index " << i;
        EXPECT_EQ(pa.vel, pb.vel) << "player index " << i;
        EXPECT_EQ(pa.body, pb.body) << "player index " << i;
        ++compared;
    }
    EXPECT_EQ(compared, 21);
    EXPECT_NE(wa.players[4].view_width, wb.players[4].view_width);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fuzzball::server
