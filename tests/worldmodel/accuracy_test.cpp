// World-model accuracy on the real rcssserver 19 recordings with default noise: every
// recorded player's received messages (and sent commands) are replayed and the estimate at
// the end of each cycle's sensing phase is compared with truth.jsonl (from the game log).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "tests/worldmodel/trace_truth.hpp"
#include "worldmodel/trace_replay.hpp"
#include "worldmodel/world_model.hpp"

namespace fuzzball::wm {
namespace {

namespace fs = std::filesystem;

struct Stat {
    std::vector<double> v;
    void add(double x) { v.push_back(x); }
    double mean() const {
        if (v.empty()) return NAN;
        double s = 0;
        for (double x : v) s += x;
        return s / static_cast<double>(v.size());
    }
    double p95() const {
        if (v.empty()) return NAN;
        std::vector<double> s = v;
        std::sort(s.begin(), s.end());
        return s[std::min(s.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(s.size())))];
    }
    void merge(const Stat& o) { v.insert(v.end(), o.v.begin(), o.v.end()); }
};

struct Metrics {
    Stat self_pos, self_body, ball_pos, ball_vel, ball_pos_any, mates, opps;
    int ball_near_cycles = 0;  // true ball within 20 m
    int ball_excluded = 0;     // ... but moved by the trainer since the model last saw it
    void merge(const Metrics& o) {
        self_pos.merge(o.self_pos);
        self_body.merge(o.self_body);
        ball_pos.merge(o.ball_pos);
        ball_vel.merge(o.ball_vel);
        ball_pos_any.merge(o.ball_pos_any);
        mates.merge(o.mates);
        opps.merge(o.opps);
        ball_near_cycles += o.ball_near_cycles;
        ball_excluded += o.ball_excluded;
    }
};

constexpr double kBallRange = 20.0;
constexpr int kFreshBallCycles = 5;   // a ball estimate at most this old counts as fresh
constexpr int kPlayerMaxAge = 10;

Metrics replayLog(const fs::path& log, const std::map<int, test::TruthCycle>& truth,
                  const std::vector<int>& ball_moves) {
    Metrics m;
    WorldModel wm;
    TraceReplayer replay(wm);
    std::ifstream in(log);
    std::string line;
    int last_time = -1;
    while (std::getline(in, line)) {
        if (!replay.feed(line)) continue;
        if (wm.time() == last_time || !wm.side()) continue;
        last_time = wm.time();
        const auto it = truth.find(wm.time());
        if (it == truth.end()) continue;
        const auto& t = it->second;
        const char my_side = static_cast<char>(*wm.side());
        const auto me_it = t.players.find({my_side, wm.unum()});
        if (me_it == t.players.end()) continue;
        const auto& me = me_it->second;
        const SelfState& s = wm.self();
        m.self_pos.add(std::hypot(s.pos.x() - me.x, s.pos.y() - me.y));
        m.self_body.add(std::abs(core::rad2deg(core::normalizeAngle(s.body_rad - core::deg2rad(me.body_deg)))));
        // Not seen since the trainer's last placement: excluded (counted in `excluded`).
        const int last_seen = wm.time() - wm.ball().pos_age_cycles;
        const auto move = std::upper_bound(ball_moves.begin(), ball_moves.end(), wm.time());
        const bool stale = move != ball_moves.begin() && last_seen < *std::prev(move);
        if (stale && std::hypot(t.bx - me.x, t.by - me.y) < kBallRange) ++m.ball_excluded;
        if (!stale && std::hypot(t.bx - me.x, t.by - me.y) < kBallRange) {
            ++m.ball_near_cycles;
            const BallState& b = wm.ball();
            if (b.known) {
                const double e = std::hypot(b.pos.x() - t.bx, b.pos.y() - t.by);
                m.ball_pos_any.add(e);
                if (b.pos_age_cycles <= kFreshBallCycles) {
                    m.ball_pos.add(e);
                    m.ball_vel.add(std::hypot(b.vel.x() - t.bvx, b.vel.y() - t.bvy));
                }
            }
        }
        for (const auto& p : wm.players()) {
            if (!p.side || p.unum == 0 || p.age_cycles > kPlayerMaxAge ||
                p.pos_sigma_m >= PlayerTracker::kMaxSigma)
                continue;
            const auto tp = t.players.find({static_cast<char>(*p.side), p.unum});
            if (tp == t.players.end()) continue;
            const double e = std::hypot(p.pos.x() - tp->second.x, p.pos.y() - tp->second.y);
            (*p.side == *wm.side() ? m.mates : m.opps).add(e);
        }
    }
    EXPECT_EQ(replay.rejectedMessages(), 0) << log << ": " << replay.lastError();
    return m;
}

void printRow(const std::string& name, const Metrics& m) {
    auto cell = [](const Stat& s) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%6.3f %6.3f", s.mean(), s.p95());
        return std::string(buf);
    };
    const double coverage = m.ball_near_cycles > 0
                                ? 100.0 * static_cast<double>(m.ball_pos.v.size()) / m.ball_near_cycles
                                : NAN;
    std::printf("%-22s %5zu | %s | %s | %s %5.1f%% %4d | %s | %s | %s | %s\n", name.c_str(),
                m.self_pos.v.size(), cell(m.self_pos).c_str(), cell(m.self_body).c_str(),
                cell(m.ball_pos).c_str(), coverage, m.ball_excluded, cell(m.ball_vel).c_str(),
                cell(m.ball_pos_any).c_str(), cell(m.mates).c_str(), cell(m.opps).c_str());
}

void printHeader() {
    std::printf("\n%-22s %5s | %-13s | %-13s | %-13s %11s | %-13s | %-13s | %-13s | %-13s\n", "log",
                "cyc", "self pos m", "body deg", "ball<20m fresh", "cover excl", "ball vel m/c",
                "ball<20m any", "teammates m", "opponents m");
    std::printf("%-22s %5s | %-13s | %-13s | %-13s %11s | %-13s | %-13s | %-13s | %-13s\n", "", "",
                "mean   p95", "mean   p95", "mean   p95", "", "mean   p95", "mean   p95", "mean   p95",
                "mean   p95");
}

// Upper limits per recording, 1.3 (ball) to 1.5 times what the world model achieved when
// they were set (the printed table), so a real loss of accuracy fails; coverage: the share of cycles
// with the ball within 20 m in which a fresh estimate existed, a lower limit.
struct Limits {
    const char* scenario;
    double self_mean, self_p95, body_mean;
    double ball_mean, ball_any_mean, ball_vel_mean, min_coverage;
    double mates_mean, opps_mean;
};

// measured: walk 0.017 0.038 0.152 | 0.207 0.181 0.032 67% | 1.23 1.56
//           play 0.022 0.057 0.020 | 0.416 0.758 0.047 53% | 0.44 1.04
//           long 0.023 0.046 0.293 | 0.242 0.680 0.039 57% | 0.92 1.12
const Limits kLimits[] = {
    {"noisy_walk", 0.03, 0.06, 0.25, 0.27, 0.28, 0.05, 0.60, 1.85, 2.35},
    {"noisy_play", 0.035, 0.085, 0.035, 0.54, 1.1, 0.07, 0.47, 0.66, 1.55},
    {"noisy_long", 0.035, 0.07, 0.45, 0.32, 1.0, 0.06, 0.51, 1.4, 1.7},
};

// Every quantity must have been measured, or its limit proves nothing.
void expectSamples(const Metrics& m) {
    const std::pair<const char*, const Stat*> stats[] = {{"ball fresh", &m.ball_pos},
                                                         {"ball velocity", &m.ball_vel},
                                                         {"ball any", &m.ball_pos_any},
                                                         {"teammates", &m.mates},
                                                         {"opponents", &m.opps}};
    for (const auto& [what, st] : stats) EXPECT_GE(st->v.size(), 20u) << "too few samples: " << what;
    EXPECT_GT(m.ball_near_cycles, 20);
}

// Test names and CTest listings show the scenario, not the bytes of the limits.
void PrintTo(const Limits& limits, std::ostream* os) { *os << limits.scenario; }

class worldmodel_accuracy : public ::testing::TestWithParam<Limits> {};

TEST_P(worldmodel_accuracy, MeetsTargets) {
    const Limits& lim = GetParam();
    FUZZBALL_REQUIRE_SHARED(shared);
    const fs::path dir = shared / "rcss-traces" / lim.scenario;
    ASSERT_TRUE(fs::exists(dir / "truth.jsonl")) << dir << " has no truth.jsonl";
    const auto truth = test::loadTruth(dir / "truth.jsonl");
    const auto ball_moves = test::trainerBallMoves(dir / "scenario.json");
    ASSERT_FALSE(truth.empty());
    std::vector<fs::path> logs;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("player_", 0) == 0 && e.path().extension() == ".log") logs.push_back(e.path());
    }
    std::sort(logs.begin(), logs.end());
    ASSERT_FALSE(logs.empty());
    printHeader();
    Metrics all;
    for (const auto& log : logs) {
        const Metrics m = replayLog(log, truth, ball_moves);
        printRow(log.stem().string(), m);
        EXPECT_GT(m.self_pos.v.size(), truth.size() * 9 / 10) << log;
        all.merge(m);
    }
    printRow(std::string(lim.scenario) + " (all)", all);
    expectSamples(all);
    EXPECT_LT(all.self_pos.mean(), lim.self_mean);
    EXPECT_LT(all.self_pos.p95(), lim.self_p95);
    EXPECT_LT(all.self_body.mean(), lim.body_mean);
    EXPECT_LT(all.ball_pos.mean(), lim.ball_mean);
    EXPECT_LT(all.ball_pos_any.mean(), lim.ball_any_mean);
    EXPECT_LT(all.ball_vel.mean(), lim.ball_vel_mean);
    EXPECT_GE(static_cast<double>(all.ball_pos.v.size()) / all.ball_near_cycles, lim.min_coverage)
        << "fresh ball estimates in " << all.ball_pos.v.size() << " of " << all.ball_near_cycles
        << " cycles with the ball within " << kBallRange << " m";
    EXPECT_LT(all.mates.mean(), lim.mates_mean);
    EXPECT_LT(all.opps.mean(), lim.opps_mean);
}

INSTANTIATE_TEST_SUITE_P(NoisyRecordings, worldmodel_accuracy, ::testing::ValuesIn(kLimits),
                         [](const auto& info) { return std::string(info.param.scenario); });

}  // namespace
}  // namespace fuzzball::wm
