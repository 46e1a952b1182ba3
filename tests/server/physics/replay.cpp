// The replay driver (see replay.hpp): which steps can be compared, what the referee moved,
// the comparison with truth and the report. The server it runs is in replay_server.cpp.
#include "tests/server/physics/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/field.hpp"
#include "server/physics/goal_posts.hpp"
#include "tests/server/physics/replay_server.hpp"

namespace fuzzball::server::physics::testing {

namespace {

using core::deg2rad;
using core::rad2deg;

double printResolution(double v) {
    if (v == 0.0) return 0.0;
    // %g with 6 significant digits: half a unit of the 6th digit.
    const double e = std::floor(std::log10(std::fabs(v)));
    return 0.5 * std::pow(10.0, e - 5.0);
}

double angleDiffDeg(double a_deg, double b_deg) {
    return std::fabs(rad2deg(core::normalizeAngle(deg2rad(a_deg - b_deg))));
}

}  // namespace

const char* quantityName(int q) {
    static const char* const names[kQuantityCount] = {"pos",      "vel",     "body",     "neck",
                                                      "stamina",  "effort",  "recovery", "capacity",
                                                      "ball pos", "ball vel"};
    return names[q];
}

double tolerance(int q, double truth_value) {
    // Input (truth at k) and output (truth at k+1) are both rounded to 6 digits.
    const double print = 2.0 * printResolution(truth_value);
    switch (q) {
        case kPos:
        case kVel:
        case kBallPos:
        case kBallVel:
            return 1e-3;
        case kBody:
        case kNeck:
            return 0.1;
        case kStamina:
            return 1.0;
        default:
            return std::max(1e-4, print);
    }
}

// ---- driver --------------------------------------------------------------------------

Replayer::Replayer(const Recording& rec) : rec_(rec) {}

ReplayReport Replayer::replayOneStep() {
    return run(0, static_cast<int>(rec_.truth.size()) - 1, false, false);
}

ReplayReport Replayer::freeRun(int first, int last) {
    return run(first, last, true, false);
}

ReplayReport Replayer::replayWithNoiseBounds() {
    return run(0, static_cast<int>(rec_.truth.size()) - 1, false, true);
}

// Noise-bound mode: why a step's recorded result may lie outside the noise we bound, or "".
std::string Replayer::noiseSkipReason(const ReplayServer& sim, const TruthStep& next) const {
    for (const auto& p : sim.players)
        if (p.random_outcome) return "tackle / catch outcome is a random draw";
    bool collision = sim.collided, post = false;
    for (const auto& tp : next.players) {
        collision |= tp.flags.find("ball_collide") != std::string::npos ||
                     tp.flags.find("player_collide") != std::string::npos;
        post |= tp.flags.find("post_collide") != std::string::npos;
    }
    if (collision) return "collision (its outcome depends on the noise)";
    if (post) return "goal-post bounce (amplifies the noise; see PostBouncesExplainedByNoise)";
    // The touch referee acts once the ball is wholly over a line (TouchRef uses the ball
    // size): whether the noisy ball got there is a draw.
    const double margin = rec_.init.sp.ball_size;
    auto outside = [margin](const Vec2& b) {
        return std::fabs(b.x()) > core::field::kHalfLength + margin ||
               std::fabs(b.y()) > core::field::kHalfWidth + margin;
    };
    if (outside(sim.ball().pos) || outside(Vec2(next.ball.x, next.ball.y)))
        return "ball leaves the pitch (referee: drop ball / kick-in)";
    return "";
}

// The recorded commands of step k: the trainer's first (and the start commands at step 0),
// then each player's in scenario order.
void Replayer::sendCommands(ReplayServer& sim, int k) const {
    if (k == 0)
        for (const auto& c : rec_.scenario.start) sim.trainerCommand(c);
    if (auto* cmds = rec_.scenario.commandsOf("trainer", k))
        for (const auto& c : *cmds) sim.trainerCommand(c);
    for (auto& p : sim.players)
        if (auto* cmds = rec_.scenario.commandsOf(p.info.id, k))
            for (const auto& c : *cmds) sim.playerCommand(p, c);
}

// The server after step k against the truth of step k+1: the play mode its referee called,
// the ball and every body, each quantity within its tolerance (plus the noise budget).
void Replayer::compare(const ReplayServer& sim, const TruthStep& next, int k, ReplayReport& report) const {
    auto record = [&](int q, const std::string& who, double err, double truth_value, double budget = 0.0) {
        if (err > report.worst[q]) {
            report.worst[q] = err;
            report.worst_step[q] = k;
        }
        if (budget > 0.0)
            report.worst_budget_use = std::max(report.worst_budget_use, err / (budget + tolerance(q, truth_value)));
        const double allowed = tolerance(q, truth_value) + budget;
        if (err > allowed) report.mismatches.push_back(Mismatch{k, who + " " + quantityName(q), err, allowed});
    };
    if (sim.mode() != next.playmode)
        report.mismatches.push_back(Mismatch{k, "play mode " + sim.mode() + " (recorded " + next.playmode + ")", 1.0, 0.0});
    const Vec2 bp(next.ball.x, next.ball.y), bv(next.ball.vx, next.ball.vy);
    record(kBallPos, "ball", (sim.ball().pos - bp).norm(), 0.0, sim.ball_pos_budget);
    record(kBallVel, "ball", (sim.ball().vel - bv).norm(), 0.0, sim.ball_pos_budget * rec_.init.sp.ball_decay);
    for (const auto& p : sim.players) {
        const TruthPlayer* tp = next.find(p.info.side, p.info.unum);
        if (!tp) continue;
        const PlayerBody& b = sim.body(p);
        const std::string& who = p.info.id;
        record(kPos, who, (b.pos - Vec2(tp->x, tp->y)).norm(), 0.0, p.pos_budget);
        record(kVel, who, (b.vel - Vec2(tp->vx, tp->vy)).norm(), 0.0, p.pos_budget * b.type->player_decay);
        record(kBody, who, angleDiffDeg(rad2deg(b.body), tp->body), 0.0, rad2deg(p.body_budget));
        record(kNeck, who, angleDiffDeg(rad2deg(b.neck), tp->neck), 0.0);
        record(kStamina, who, std::fabs(b.stamina - tp->stamina), tp->stamina);
        record(kEffort, who, std::fabs(b.effort - tp->effort), tp->effort);
        record(kRecovery, who, std::fabs(b.recovery - tp->recovery), tp->recovery);
        record(kCapacity, who, std::fabs(b.capacity - tp->capacity), tp->capacity);
    }
}

// The server's own referee acts in the think phase and the step as rcssserver's did, so
// every step is compared, the referee's placements and play modes included.
ReplayReport Replayer::run(int first, int last, bool carry, bool bounds) {
    ReplayReport report;
    report.scenario = rec_.scenario.name;
    ReplayServer sim(rec_, bounds);
    const int n = std::min(last, static_cast<int>(rec_.truth.size()) - 1);
    for (int k = 0; k < n; ++k) {
        const TruthStep& now = rec_.truth[static_cast<size_t>(k)];
        const TruthStep& next = rec_.truth[static_cast<size_t>(k + 1)];
        if (!now.present || !next.present) {
            if (k >= first) ++report.skipped["no truth line (rcg has none before kick-off)"];
            continue;
        }
        sim.beginStep();
        if (!carry || k <= first) sim.load(now);
        else sim.loadMode(now);
        sendCommands(sim, k);
        sim.step();
        if (k < first) continue;
        std::string reason = sim.skip;
        if (reason.empty() && bounds) reason = noiseSkipReason(sim, next);
        if (!reason.empty()) {
            ++report.skipped[reason];
            continue;
        }
        ++report.compared;
        report.compared_steps.push_back(k);
        if (sim.trainer_moved) ++report.with_trainer_moves;
        compare(sim, next, k, report);
    }
    return report;
}

std::vector<PostBounce> Replayer::explainPostBounces() {
    std::vector<PostBounce> out;
    for (size_t k = 1; k < rec_.truth.size(); ++k) {
        const TruthStep& before = rec_.truth[k - 1];
        const TruthStep& after = rec_.truth[k];
        if (!before.present || !after.present) continue;
        for (const auto& tp : after.players) {
            if (tp.flags.find("post_collide") == std::string::npos) continue;
            ReplayServer sim(rec_, true);
            sim.load(before);
            ReplayServer::Player* p = sim.find(tp.side, tp.unum);
            if (!p) continue;
            if (auto* cmds = rec_.scenario.commandsOf(p->info.id, static_cast<int>(k - 1))) {
                for (const auto& c : *cmds) sim.playerCommand(*p, c);
            }
            const PlayerBody b = sim.afterLegs(*p);
            const core::ServerParams& sp = sim.params();
            const Vec2 v = velocityBeforeNoise(b.vel, b.accel, sp.player_accel_max, b.type->player_speed_max);
            Rng rng(1);
            PostBounce pb;
            pb.step = static_cast<int>(k - 1);
            pb.who = p->info.id;
            pb.max_noise = rec_.init.sp.player_rand * v.norm();
            pb.residual = 1e9;
            // The server drew r ~ U(0, max) and a direction ~ U(-pi, pi): search that disc.
            const Vec2 truth_pos(tp.x, tp.y), truth_vel(tp.vx, tp.vy);
            for (int i = 0; i <= 200; ++i) {
                for (int j = 0; j < 720; ++j) {
                    const double r = pb.max_noise * i / 200.0;
                    const double th = -core::kPi + 2.0 * core::kPi * j / 720.0;
                    const PostStep st = stepWithPosts(b.pos, v + core::polar(r, th),
                                                      b.type->player_size, sp, rng);
                    const double e = std::max((st.pos - truth_pos).norm(),
                                              (st.vel * b.type->player_decay - truth_vel).norm());
                    if (st.collided && e < pb.residual) {
                        pb.residual = e;
                        pb.noise = r;
                    }
                }
            }
            out.push_back(pb);
        }
    }
    return out;
}

std::vector<std::pair<int, int>> freeSegments(const ReplayReport& report, const Recording& rec,
                                              int min_len) {
    std::vector<std::pair<int, int>> out;
    auto clean = [&](int k) {
        if (!std::binary_search(report.compared_steps.begin(), report.compared_steps.end(), k))
            return false;
        if (k == 0 && !rec.scenario.start.empty()) return false;
        return rec.scenario.commandsOf("trainer", k) == nullptr;
    };
    const int n = static_cast<int>(rec.truth.size()) - 1;
    int k = 0;
    while (k < n) {
        if (!clean(k)) {
            ++k;
            continue;
        }
        int end = k;
        while (end < n && clean(end)) ++end;
        if (end - k >= min_len) out.emplace_back(k, end);
        k = end;
    }
    return out;
}

std::string formatTableHeader() {
    std::ostringstream o;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%-15s %5s %5s", "scenario", "cmp", "skip");
    o << buf;
    for (int q = 0; q < kQuantityCount; ++q) {
        std::snprintf(buf, sizeof buf, " %10s", quantityName(q));
        o << buf;
    }
    o << "  result";
    return o.str();
}

std::string formatTableRow(const ReplayReport& r) {
    std::ostringstream o;
    int skipped = 0;
    for (const auto& [reason, count] : r.skipped) skipped += count;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%-15s %5d %5d", r.scenario.c_str(), r.compared, skipped);
    o << buf;
    for (int q = 0; q < kQuantityCount; ++q) {
        std::snprintf(buf, sizeof buf, " %10.3g", r.worst[q]);
        o << buf;
    }
    o << (r.mismatches.empty() ? "  pass" : "  FAIL");
    return o.str();
}

}  // namespace fuzzball::server::physics::testing
