// Whole games (reference 5.2, 7.2): two scripted sides play a full 6000-cycle game in synch
// mode with auto_mode; the game ends by itself game_over_wait cycles after time_over, the
// logs are renamed after the result, and the .rcg parses with core/rcg and holds a show for
// every cycle of play.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/rcg/rcg_reader.hpp"
#include "tests/server/scripted_match.hpp"

namespace fuzzball::server {
namespace {

namespace fs = std::filesystem;

using testing::freshDir;
using testing::loggedGame;

SimulationOptions matchOptions(const fs::path& dir, unsigned seed) {
    SimulationOptions o = loggedGame(dir, seed);
    o.sp.text_logging = true;
    return o;
}

std::vector<fs::path> filesWithSuffix(const fs::path& dir, const std::string& suffix) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
            out.push_back(e.path());
    }
    return out;
}

TEST(game_FullMatch, SixThousandCyclesWithScriptedSides) {
    const fs::path dir = freshDir("full_match");
    int left_score = 0, right_score = 0, final_time = 0, halves = 0;
    {
        testing::ScriptedMatch match(matchOptions(dir, 11), "Alpha", "Beta");
        ASSERT_EQ(match.sim().connectedPlayers(), 22);
        match.play(20000);
        ASSERT_TRUE(match.sim().gameOver()) << "the game did not end by itself";
        const World& w = match.sim().world();
        EXPECT_EQ(w.mode, core::PlayMode::TimeOver);
        left_score = w.teams[0].score;
        right_score = w.teams[1].score;
        final_time = w.time;
        halves = final_time / w.sp.halfTimeCycles();
        // incomplete.rcg while running
        EXPECT_TRUE(fs::exists(dir / "incomplete.rcg"));
    }
    EXPECT_FALSE(fs::exists(dir / "incomplete.rcg"));
    EXPECT_FALSE(fs::exists(dir / "incomplete.rcl"));
    const auto rcgs = filesWithSuffix(dir, ".rcg");
    ASSERT_EQ(rcgs.size(), 1u);
    const std::string name = rcgs[0].filename().string();
    const std::string result = "Alpha_" + std::to_string(left_score) + "-vs-Beta_" + std::to_string(right_score);
    // YYYYMMDDHHMMSS-Alpha_L-vs-Beta_R.rcg (game_log_dated)
    EXPECT_EQ(name.size(), 15 + result.size() + 4) << name;
    EXPECT_NE(name.find("-" + result + ".rcg"), std::string::npos) << name;
    EXPECT_EQ(filesWithSuffix(dir, ".rcl").size(), 1u);

    auto log = core::rcg::readGameLogFile(rcgs[0].string());
    ASSERT_TRUE(log) << log.error().message;
    EXPECT_EQ(log->version, 6);
    ASSERT_TRUE(log->server_params.has_value());
    EXPECT_EQ(log->player_types.size(), 18u);

    // A show for every cycle of play: times 1..final except the cycles at which a half ended
    // (that step switched to before_kick_off, which is not logged); stopped-clock cycles
    // (goal_l/r) repeat a time. The time_over cycle is logged once.
    std::set<int> times;
    for (const auto& s : log->shows) times.insert(s.time);
    ASSERT_FALSE(times.empty());
    EXPECT_EQ(*times.begin(), 1);
    EXPECT_EQ(*times.rbegin(), final_time);
    std::set<int> half_ends;
    if (final_time >= 6000) half_ends.insert(3000);
    for (int t = 1; t <= final_time; ++t) {
        if (half_ends.count(t)) EXPECT_EQ(times.count(t), 0u) << t;
        else EXPECT_EQ(times.count(t), 1u) << t;
    }
    EXPECT_GE(log->shows.size(), 5999u);
    for (const auto& s : log->shows) ASSERT_EQ(s.players.size(), 22u);

    ASSERT_FALSE(log->teams.empty());
    const auto& last = log->teams.back();
    EXPECT_EQ(last.left, "Alpha");
    EXPECT_EQ(last.right, "Beta");
    EXPECT_EQ(last.left_score, left_score);
    EXPECT_EQ(last.right_score, right_score);
    ASSERT_FALSE(log->play_modes.empty());
    EXPECT_EQ(log->play_modes.front().mode, core::PlayMode::KickOff_L);
    EXPECT_EQ(log->play_modes.front().time, 1);
    EXPECT_EQ(log->play_modes.back().mode, core::PlayMode::TimeOver);
    bool second_half = false;
    std::string around;
    for (const auto& pm : log->play_modes) {
        // The mode in force at 3001 (a late goal may have made it kick_off_r already, and an
        // unchanged mode is not logged again).
        if (pm.time <= 3001) second_half = pm.mode == core::PlayMode::KickOff_R;
        if (pm.time >= 2950 && pm.time <= 3050)
            around += " " + std::to_string(pm.time) + ":" + std::string(core::playModeName(pm.mode));
    }
    EXPECT_TRUE(second_half) << "no kick_off_r at the start of the second half; play modes around it:" << around;
    ASSERT_FALSE(log->messages.empty());
    EXPECT_NE(log->messages.back().text.find("(result "), std::string::npos);
    EXPECT_NE(log->messages.back().text.find(result), std::string::npos);
    (void)halves;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fuzzball::server

namespace fuzzball::server {
namespace {

bool isPenaltyMode(core::PlayMode m) {
    return m >= core::PlayMode::PenaltySetup_L && m <= core::PlayMode::PenaltyScore_R;
}

// Short halves, a level score after extra time: the shoot-out decides and the game ends. The
// draw is made, not hoped for: until the shoot-out the trainer puts the ball back on the
// centre spot every cycle, so nobody can score whatever the scripted players do.
TEST(game_PenaltyShootOut, DrawnGameEndsAfterPenalties) {
    SimulationOptions o;
    o.seed = 3;
    o.pp.random_seed = 1;
    o.sp.synch_mode = true;
    o.sp.auto_mode = true;
    o.sp.coach_w_referee = true;  // a trainer may connect, the referee still runs the game
    o.write_logs = false;
    o.sp.half_time = 3;        // 30 cycles
    o.sp.extra_half_time = 2;  // 20 cycles
    o.sp.kick_off_wait = 5;
    testing::ScriptedMatch match(o, "Alpha", "Beta");
    ASSERT_TRUE(match.connectTrainer());
    match.keepMessages(true);
    const World& w = match.sim().world();
    int level_steps = 0;
    while (level_steps < 20000 && !isPenaltyMode(w.mode) && match.cycle()) {
        match.trainer("(move (ball) 0 0)");
        ASSERT_LT(w.ball.pos.norm(), 1e-9) << "the trainer's move was not executed";
        ++level_steps;
    }
    ASSERT_TRUE(isPenaltyMode(w.mode)) << "no shoot-out after " << level_steps << " steps";
    EXPECT_EQ(w.teams[0].score, 0);
    EXPECT_EQ(w.teams[1].score, 0);
    EXPECT_GE(w.time, w.sp.halfTimeCycles() * w.sp.nr_normal_halfs +
                          w.sp.extraHalfTimeCycles() * w.sp.nr_extra_halfs);
    match.play(20000);
    ASSERT_TRUE(match.sim().gameOver());
    std::vector<std::string> referee;
    for (const std::string& m : match.received(2))
        if (m.find(" referee ") != std::string::npos) referee.push_back(m.substr(m.find("referee ") + 8));
    auto heard = [&](const std::string& s) {
        for (const auto& r : referee)
            if (r.rfind(s, 0) == 0) return true;
        return false;
    };
    EXPECT_TRUE(heard("half_time"));
    EXPECT_TRUE(heard("time_extended"));
    EXPECT_TRUE(heard("penalty_onfield_"));
    EXPECT_TRUE(heard("penalty_setup_"));
    EXPECT_TRUE(heard("penalty_winner_") || heard("penalty_draw"));
    // the call follows the penalty goals (pen_random_winner is off)
    const int pen_l = w.teams[0].pen_score, pen_r = w.teams[1].pen_score;
    EXPECT_EQ(heard("penalty_winner_l"), pen_l > pen_r) << pen_l << ":" << pen_r;
    EXPECT_EQ(heard("penalty_winner_r"), pen_r > pen_l) << pen_l << ":" << pen_r;
    EXPECT_EQ(heard("penalty_draw"), pen_l == pen_r) << pen_l << ":" << pen_r;
    EXPECT_EQ(w.mode, core::PlayMode::TimeOver);
    // the shoot-out does not change the score of the game
    EXPECT_EQ(w.teams[0].score, 0);
    EXPECT_EQ(w.teams[1].score, 0);
    const int kicks = w.teams[0].pen_score + w.teams[0].pen_miss + w.teams[1].pen_score + w.teams[1].pen_miss;
    EXPECT_GE(kicks, 6);  // someone leads for good after 3 kicks each at the earliest
    EXPECT_LE(kicks, 2 * (w.sp.pen_nr_kicks + w.sp.pen_max_extra_kicks) + 1);
}

}  // namespace
}  // namespace fuzzball::server
