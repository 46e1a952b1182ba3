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

Replayer::Replayer(const Recording& rec)
    : rec_(rec),
      types_(generatePlayerTypes(rec.init.sp, rec.init.pp,
                                 static_cast<unsigned int>(rec.init.pp.random_seed))) {}

ReplayReport Replayer::replayOneStep() {
    return run(0, static_cast<int>(rec_.truth.size()) - 1, false, false);
}

ReplayReport Replayer::freeRun(int first, int last) {
    return run(first, last, true, false);
}

ReplayReport Replayer::replayWithNoiseBounds() {
    return run(0, static_cast<int>(rec_.truth.size()) - 1, false, true);
}

// Referee moves that the physics does not make (the other engineer's referee does):
// - back_pass / catch_fault: 30 cycles of wait, in the last 5 the referee places players;
// - free kicks: opponents within 9.15 m (+ size) of the ball are pushed away each cycle.
std::string Replayer::refereeAction(int k, const std::string& mode, const ReplayServer& sim) const {
    if (mode != rec_.truth[static_cast<size_t>(k)].playmode) return "";  // trainer changed it
    if (startsWith(mode, "back_pass") || startsWith(mode, "catch_fault")) {
        int start = k;
        while (start > 0 && rec_.truth[static_cast<size_t>(start - 1)].playmode == mode) --start;
        // The referee's timer counts from the step that changed the mode (start - 1).
        const int timer = k - start + 2;
        if (timer > 30 - 5) return "referee places players (" + mode + " wait, clear phase)";
        return "";
    }
    const bool free_kick = freeKickMode(mode) || startsWith(mode, "indirect_free_kick");
    if (!free_kick) return "";
    const char kicker = mode.back();
    for (const auto& p : sim.players) {
        if (p.info.side == kicker) continue;
        // Players the referee left on the edge of the circle stay there: only inside counts.
        const PlayerBody& b = sim.body(p);
        if ((b.pos - sim.ball().pos).norm() < 9.15 + b.type->player_size - 1e-4) {
            return "referee clears opponents from the free-kick ball";
        }
    }
    return "";
}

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

        if (k == 0) {
            for (const auto& c : rec_.scenario.start) sim.trainerCommand(c);
        }
        if (auto* cmds = rec_.scenario.commandsOf("trainer", k)) {
            for (const auto& c : *cmds) sim.trainerCommand(c);
        }
        for (auto& p : sim.players) {
            if (auto* cmds = rec_.scenario.commandsOf(p.info.id, k)) {
                for (const auto& c : *cmds) sim.playerCommand(p, c);
            }
        }
        const std::string mode_in_step = sim.mode();
        sim.step();

        if (k < first) continue;
        std::string reason = sim.skip;
        if (reason.empty()) reason = refereeAction(k, mode_in_step, sim);
        // At a play-mode change the referee may move objects; what it moves is left out.
        char skip_side = 0;  // players of this side are not compared
        bool skip_ball = false;
        std::string partial_note;
        if (reason.empty() && next.playmode != mode_in_step) {
            const std::string change = mode_in_step + " -> " + next.playmode;
            if (startsWith(next.playmode, "goalie_catch_ball_")) {
                // Caught: the free-kick referee clears the catcher's opponents off the ball.
                skip_side = next.playmode.back() == 'l' ? 'r' : 'l';
                partial_note =
                    "play mode " + change + ": opponents (cleared by the referee) not compared";
            } else if (startsWith(next.playmode, "back_pass_")) {
                // The referee puts the ball of the indirect free kick outside the goal area.
                skip_ball = true;
                partial_note =
                    "play mode " + change + ": ball (placed by the referee) not compared";
            } else if (next.playmode == "play_on" || startsWith(next.playmode, "catch_fault_") ||
                       startsWith(next.playmode, "free_kick_") ||
                       startsWith(next.playmode, "indirect_free_kick_")) {
                partial_note = "play mode " + change + ": compared in full";
            } else {
                reason = "play mode " + change + " (referee)";
            }
        }
        if (reason.empty() && (mode_in_step == "before_kick_off" || mode_in_step == "time_over")) {
            reason = "mode " + mode_in_step;
        }
        if (reason.empty() && bounds) {
            for (const auto& p : sim.players) {
                if (p.random_outcome) reason = "tackle / catch outcome is a random draw";
            }
            bool truth_collision = false;
            for (const auto& tp : next.players) {
                truth_collision |= tp.flags.find("ball_collide") != std::string::npos ||
                                   tp.flags.find("player_collide") != std::string::npos;
            }
            if (reason.empty() && (sim.collided || truth_collision)) {
                reason = "collision (its outcome depends on the noise)";
            }
            bool post = false;
            for (const auto& tp : next.players)
                post |= tp.flags.find("post_collide") != std::string::npos;
            if (reason.empty() && post) {
                reason = "goal-post bounce (amplifies the noise; see PostBouncesExplainedByNoise)";
            }
            // The touch referee acts once the ball is wholly over a line (TouchRef uses the
            // ball size); the drop ball puts it back on the line.
            const double margin = rec_.init.sp.ball_size;
            auto outside = [margin](const Vec2& b) {
                return std::fabs(b.x()) > core::field::kHalfLength + margin ||
                       std::fabs(b.y()) > core::field::kHalfWidth + margin;
            };
            if (reason.empty() &&
                (outside(sim.ball().pos) || outside(Vec2(next.ball.x, next.ball.y)))) {
                reason = "ball leaves the pitch (referee: drop ball / kick-in)";
            }
        }
        if (!reason.empty()) {
            ++report.skipped[reason];
            continue;
        }
        if (!partial_note.empty()) {
            ++report.partial[partial_note];
            report.partial_steps.push_back(k);
        }
        ++report.compared;
        report.compared_steps.push_back(k);
        if (sim.trainer_moved) ++report.with_trainer_moves;

        auto record = [&](int q, const std::string& who, double err, double truth_value,
                          double budget = 0.0) {
            if (err > report.worst[q]) {
                report.worst[q] = err;
                report.worst_step[q] = k;
            }
            if (budget > 0.0)
                report.worst_budget_use =
                    std::max(report.worst_budget_use, err / (budget + tolerance(q, truth_value)));
            const double allowed = tolerance(q, truth_value) + budget;
            if (err > allowed)
                report.mismatches.push_back(Mismatch{k, who + " " + quantityName(q), err, allowed});
        };
        const Vec2 bp(next.ball.x, next.ball.y), bv(next.ball.vx, next.ball.vy);
        const double sp_ball_decay = rec_.init.sp.ball_decay;
        if (!skip_ball) {
            record(kBallPos, "ball", (sim.ball().pos - bp).norm(), 0.0, sim.ball_pos_budget);
            record(kBallVel, "ball", (sim.ball().vel - bv).norm(), 0.0,
                   sim.ball_pos_budget * sp_ball_decay);
        }
        for (auto& p : sim.players) {
            if (p.info.side == skip_side) continue;
            const TruthPlayer* tp = next.find(p.info.side, p.info.unum);
            if (!tp) continue;
            const PlayerBody& b = sim.body(p);
            const std::string who = p.info.id;
            record(kPos, who, (b.pos - Vec2(tp->x, tp->y)).norm(), 0.0, p.pos_budget);
            record(kVel, who, (b.vel - Vec2(tp->vx, tp->vy)).norm(), 0.0,
                   p.pos_budget * b.type->player_decay);
            record(kBody, who, angleDiffDeg(rad2deg(b.body), tp->body), 0.0,
                   rad2deg(p.body_budget));
            record(kNeck, who, angleDiffDeg(rad2deg(b.neck), tp->neck), 0.0);
            record(kStamina, who, std::fabs(b.stamina - tp->stamina), tp->stamina);
            record(kEffort, who, std::fabs(b.effort - tp->effort), tp->effort);
            record(kRecovery, who, std::fabs(b.recovery - tp->recovery), tp->recovery);
            record(kCapacity, who, std::fabs(b.capacity - tp->capacity), tp->capacity);
        }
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
        // After a referee move the carried state would differ from the truth for good.
        if (std::find(report.partial_steps.begin(), report.partial_steps.end(), k) !=
            report.partial_steps.end()) {
            return false;
        }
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
