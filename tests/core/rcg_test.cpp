// Tests of the game-log reader (core/rcg/) on every recorded game.rcg: record counts against
// a raw line count, a show line's numbers against the raw text, and every show against
// truth.jsonl (exact for the noisy scenarios, whose truth is built from the rcg; within the
// rcg's quantisation (0.0001, angles 0.001 degrees) for the noise-off ones, whose truth
// comes from fullstate).
#include "core/rcg/rcg_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/core/shared_data.hpp"

namespace fuzzball::core {
namespace {

std::map<std::string, long> rawCounts(const std::string& text) {
    std::map<std::string, long> counts;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] != '(') continue;
        const size_t end = line.find_first_of(" ()", 1);
        ++counts[line.substr(1, end - 1)];
    }
    return counts;
}

std::set<std::string> stateNames(uint32_t state) {
    static const std::pair<uint32_t, const char*> kBits[] = {
        {rcg::kStand, "stand"}, {rcg::kKick, "kick"}, {rcg::kKickFault, "kick_fault"},
        {rcg::kGoalie, "goalie"}, {rcg::kCatch, "catch"}, {rcg::kCatchFault, "catch_fault"},
        {rcg::kBallCollide, "ball_collide"}, {rcg::kPlayerCollide, "player_collide"},
        {rcg::kTackle, "tackle"}, {rcg::kTackleFault, "tackle_fault"},
        {rcg::kPostCollide, "post_collide"}, {rcg::kFoulCharged, "foul_charged"},
        {rcg::kYellowCard, "yellow_card"}, {rcg::kRedCard, "red_card"}};
    std::set<std::string> out;
    for (const auto& [bit, name] : kBits) {
        if (state & bit) out.insert(name);
    }
    return out;
}

std::set<std::string> splitFlags(const std::string& s) {
    std::set<std::string> out;
    std::istringstream in(s);
    for (std::string f; std::getline(in, f, ',');) {
        if (!f.empty()) out.insert(f);
    }
    return out;
}

TEST(Rcg, ReadsEveryRecordedGameLog) {
    FUZZBALL_REQUIRE_SHARED(shared);
    int logs = 0;
    for (const auto& dir : test::scenarioDirs(shared)) {
        const auto file = dir / "game.rcg";
        if (!std::filesystem::exists(file)) continue;
        const std::string text = test::readFile(file);
        auto log = rcg::readGameLog(text);
        ASSERT_TRUE(log) << file << ": " << log.error().describe();
        const auto raw = rawCounts(text);
        const std::string name = dir.filename().string();
        EXPECT_EQ(log->version, 6) << name;
        EXPECT_TRUE(log->server_params && log->player_params) << name;
        EXPECT_EQ(log->player_types.size(), 18u) << name;
        EXPECT_EQ(static_cast<long>(log->shows.size()), raw.at("show")) << name;
        EXPECT_EQ(static_cast<long>(log->play_modes.size()), raw.at("playmode")) << name;
        EXPECT_EQ(static_cast<long>(log->teams.size()), raw.at("team")) << name;
        EXPECT_EQ(static_cast<long>(log->messages.size()), raw.count("msg") ? raw.at("msg") : 0)
            << name;
        ASSERT_FALSE(log->messages.empty());
        EXPECT_EQ(log->messages.back().text.rfind("(result ", 0), 0u) << name;
        EXPECT_EQ(log->teams.front().left, "TeamL") << name;
        for (const auto& show : log->shows) {
            ASSERT_EQ(show.players.size(), 22u) << name << " show " << show.time;
            for (const auto& p : show.players) EXPECT_EQ(p.count_size, 12) << name;
        }
        // The first show line's numbers against the raw text.
        const size_t at = text.find("\n(show ");
        ASSERT_NE(at, std::string::npos);
        std::istringstream first(text.substr(at + 1, text.find('\n', at + 1) - at - 1));
        std::string tok;
        first >> tok >> tok;  // "(show" TIME
        EXPECT_EQ(log->shows.front().time, std::stoi(tok)) << name;
        first >> tok;  // "((b)"
        double bx, by, bvx, bvy;
        first >> bx >> by >> bvx;
        first >> tok;  // "VY)"
        bvy = std::stod(tok);
        EXPECT_EQ(log->shows.front().ball.x_m, bx) << name;
        EXPECT_EQ(log->shows.front().ball.y_m, by) << name;
        EXPECT_EQ(log->shows.front().ball.vx_m_per_cycle, bvx) << name;
        EXPECT_EQ(log->shows.front().ball.vy_m_per_cycle, bvy) << name;
        ++logs;
    }
    EXPECT_GE(logs, 11);
}

TEST(Rcg, ShowsMatchTruth) {
    FUZZBALL_REQUIRE_SHARED(shared);
    long compared = 0;
    for (const auto& dir : test::scenarioDirs(shared)) {
        if (!std::filesystem::exists(dir / "truth.jsonl")) continue;
        auto log = rcg::readGameLogFile((dir / "game.rcg").string());
        ASSERT_TRUE(log) << log.error().describe();
        std::map<int, std::vector<const rcg::Show*>> by_time;
        for (const auto& s : log->shows) by_time[s.time].push_back(&s);
        std::istringstream in(test::readFile(dir / "truth.jsonl"));
        for (std::string line; std::getline(in, line);) {
            if (line.empty()) continue;
            const auto t = nlohmann::json::parse(line);
            const bool from_rcg = t.value("source", "") == "rcg";
            const auto it = by_time.find(t["time"].get<int>());
            // A stopped clock writes several shows with one time: only unique times compare.
            if (it == by_time.end() || it->second.size() != 1) continue;
            const rcg::Show& show = *it->second[0];
            const std::string where = dir.filename().string() + " time " + std::to_string(show.time);
            // The rcg quantises positions, velocities and stamina values to 0.0001 and angles
            // to 0.001 degrees; fullstate prints 6 significant digits.
            auto nearQ = [&](double rcg_value, const nlohmann::json& truth_value, double q) {
                const double v = truth_value.get<double>();
                if (from_rcg) return rcg_value == v;
                return std::abs(rcg_value - v) <= q + 1e-5 * std::abs(v);
            };
            auto near = [&](double rcg_value, const nlohmann::json& truth_value) {
                return nearQ(rcg_value, truth_value, 1e-4);
            };
            auto nearAngle = [&](double rcg_value, const nlohmann::json& truth_value) {
                return nearQ(rcg_value, truth_value, 1e-3);
            };
            EXPECT_TRUE(near(show.ball.x_m, t["ball"]["x"])) << where;
            EXPECT_TRUE(near(show.ball.y_m, t["ball"]["y"])) << where;
            EXPECT_TRUE(near(show.ball.vx_m_per_cycle, t["ball"]["vx"])) << where;
            EXPECT_TRUE(near(show.ball.vy_m_per_cycle, t["ball"]["vy"])) << where;
            for (const auto& q : t["players"]) {
                const auto side = q["side"].get<std::string>() == "l" ? msg::Side::Left : msg::Side::Right;
                const rcg::ShowPlayer* p = nullptr;
                for (const auto& c : show.players) {
                    if (c.side == side && c.unum == q["unum"].get<int>()) p = &c;
                }
                ASSERT_NE(p, nullptr) << where;
                const std::string w = where + " " + q["side"].get<std::string>() +
                                      std::to_string(p->unum);
                EXPECT_TRUE(p->connected()) << w;
                EXPECT_EQ(p->has(rcg::kGoalie), q["goalie"].get<bool>()) << w;
                EXPECT_EQ(p->type, q["type"].get<int>()) << w;
                EXPECT_TRUE(near(p->x_m, q["x"])) << w << " x " << p->x_m << " vs " << q["x"];
                EXPECT_TRUE(near(p->y_m, q["y"])) << w;
                EXPECT_TRUE(near(p->vx_m_per_cycle, q["vx"])) << w;
                EXPECT_TRUE(near(p->vy_m_per_cycle, q["vy"])) << w;
                EXPECT_TRUE(nearAngle(p->body_deg, q["body"])) << w << " body " << p->body_deg << " vs " << q["body"];
                EXPECT_TRUE(nearAngle(p->neck_deg, q["neck"])) << w;
                EXPECT_TRUE(near(p->stamina, q["stamina"])) << w;
                EXPECT_TRUE(near(p->effort, q["effort"])) << w;
                EXPECT_TRUE(near(p->recovery, q["recovery"])) << w;
                ASSERT_TRUE(p->capacity && p->focus_point_dist_m) << w;
                EXPECT_TRUE(near(*p->capacity, q["capacity"])) << w;
                EXPECT_TRUE(near(*p->focus_point_dist_m, q["focus_dist"])) << w;
                EXPECT_TRUE(nearAngle(*p->focus_point_dir_deg, q["focus_dir"])) << w;
                if (from_rcg) {
                    EXPECT_EQ(stateNames(p->state), splitFlags(q["flags"].get<std::string>())) << w;
                    if (q["pointto"].is_null()) {
                        EXPECT_FALSE(p->point_x_m) << w;
                    } else {
                        ASSERT_TRUE(p->point_x_m) << w;
                        EXPECT_EQ(*p->point_x_m, q["pointto"][0].get<double>()) << w;
                        EXPECT_EQ(*p->point_y_m, q["pointto"][1].get<double>()) << w;
                    }
                }
                ++compared;
            }
        }
    }
    std::cout << "rcg player states compared with truth.jsonl: " << compared << std::endl;
    EXPECT_GT(compared, 1000);
}

TEST(Rcg, HandWrittenLines) {
    const std::string text =
        "ULG5\n"
        "(playmode 0 before_kick_off)\n"
        "(team 1 A null 0 0 1 2 3 4)\n"
        "(msg 2 2 \"Recv A_1: (say \"hi\")\")\n"
        "(show 3 ((b) 1 2 3 4) ((r 7) 5 0x1001 1 2 0.1 0.2 45 -30 10 20 (v l 60) "
        "(s 7000 0.9 0.8) (f l 4) (c 1 2 3 4 5 6 7 8 9 10 11)))\n";
    auto log = rcg::readGameLog(text);
    ASSERT_TRUE(log) << log.error().describe();
    EXPECT_EQ(log->version, 5);
    ASSERT_EQ(log->teams.size(), 1u);
    EXPECT_EQ(log->teams[0].right, "");
    ASSERT_TRUE(log->teams[0].penalties);
    EXPECT_EQ((*log->teams[0].penalties)[3], 4);
    EXPECT_EQ(log->messages.at(0).text, "Recv A_1: (say \"hi\")");
    const auto& p = log->shows.at(0).players.at(0);
    EXPECT_EQ(p.side, msg::Side::Right);
    EXPECT_EQ(p.unum, 7);
    EXPECT_EQ(p.type, 5);
    EXPECT_EQ(p.state, 0x1001u);
    EXPECT_TRUE(p.has(rcg::kTackle));
    EXPECT_EQ(p.point_x_m, 10.0);
    EXPECT_EQ(p.point_y_m, 20.0);
    EXPECT_EQ(p.view_quality, msg::ViewQuality::Low);
    EXPECT_EQ(p.view_width_deg, 60.0);
    EXPECT_FALSE(p.capacity);
    EXPECT_FALSE(p.focus_point_dist_m);
    EXPECT_EQ(p.attention_side, msg::Side::Left);
    EXPECT_EQ(p.attention_unum, 4);
    EXPECT_EQ(p.count_size, 11);
    EXPECT_EQ(p.counts[10], 11);
    // Errors carry the line number and the offset in the whole log.
    const std::string bad = "ULG6\n(playmode 1 play_on)\n(playmode 2 no_such_mode)\n";
    auto e = rcg::readGameLog(bad);
    ASSERT_FALSE(e);
    EXPECT_EQ(e.error().message.rfind("line 3:", 0), 0u) << e.error().message;
    EXPECT_EQ(e.error().offset, bad.find("no_such_mode"));
}

}  // namespace
}  // namespace fuzzball::core
