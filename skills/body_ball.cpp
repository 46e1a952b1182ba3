// See body_ball.hpp.
#include "skills/body_ball.hpp"

#include <algorithm>
#include <cmath>

#include "skills/ball_push.hpp"
#include "skills/body_intercept.hpp"
#include "skills/body_model.hpp"
#include "skills/body_move.hpp"

namespace fuzzball::skills {

using core::kPi;

std::optional<BodyCommand> holdBall(const WorldView& w, const Vec2& face) {
    if (!w.ballKickable()) return interceptCommand(w);
    const core::PlayerType& t = w.type();
    const core::ServerParams& sp = w.params();
    const Vec2 self_next = w.self.pos + w.self.vel;
    const wm::PlayerState* opp = w.nearestOpponent(w.ball.pos);
    // Best spot: on the far side of us from the opponent (or in front when none is close).
    double away = w.self.body_rad;
    if (opp && (opp->pos - w.self.pos).norm() < 8.0)
        away = core::angleOf(w.self.pos - opp->pos);
    const double r = t.player_size + sp.ball_size + 0.45 * t.kickable_margin;
    const Vec2 spot = self_next + core::polar(r, away);
    const Vec2 ball_next = w.ball.pos + w.ball.vel;
    const bool safe = (ball_next - spot).norm() < 0.3 && w.ball.vel.norm() < 0.3;
    if (safe) {
        if (auto turn = turnToPoint(w, face, 0.2)) return turn;
        return std::nullopt;
    }
    // Kick the ball so that it sits still on the spot next cycle.
    const Vec2 vel1 = spot - w.ball.pos;
    const Vec2 acc = vel1 - w.ball.vel;
    const Vec2 rel = w.ball.pos - w.self.pos;
    const double rate = kickRate(t, sp, rel.norm(), core::angleOf(rel) - w.self.body_rad);
    if (rate <= 0.0) return std::nullopt;
    const double power = std::min(sp.maxpower, acc.norm() / rate);
    return kickCommand(power, core::angleOf(acc) - w.self.body_rad);
}

std::optional<BodyCommand> dribble(const WorldView& w, double dir_rad, const DribbleOptions& opt) {
    if (!w.ballKickable()) return interceptCommand(w);
    const double diff = core::normalizeAngle(dir_rad - w.self.body_rad);
    const wm::PlayerState* opp = w.nearestOpponent(w.ball.pos);
    const bool pressed = opp && (opp->pos - w.ball.pos).norm() < 2.5;
    if (std::abs(diff) > opt.max_turn_rad && !pressed && w.ball.vel.norm() < 0.5) {
        // Turning keeps the ball only if it stays kickable after its own drift.
        const Vec2 ball_next = w.ball.pos + w.ball.vel;
        const Vec2 self_next = w.self.pos + w.self.vel;
        if ((ball_next - self_next).norm() < w.kickableArea() - 0.2)
            return turnToAngle(w, dir_rad, 0.1);
        return holdBall(w, w.self.pos + core::polar(5.0, dir_rad));
    }
    const Vec2 target = w.self.pos + core::polar(opt.kick_dist_m, dir_rad);
    // End speed: what a running player matches (about its top speed's share after the kick).
    auto plan = kickToPoint(w, target, 0.6);
    if (!plan) return std::nullopt;
    return plan->command;
}

std::optional<KickPlan> pass(const WorldView& w, const Vec2& receiver, double end_speed) {
    const double decay = w.params().ball_decay;
    const double dist = (receiver - w.ball.pos).norm();
    double v0 = firstSpeedFor(dist, end_speed, decay);
    // A long pass cannot start faster than ball_speed_max: it arrives slower, which is fine.
    v0 = std::min(v0, w.params().ball_speed_max);
    KickOptions opt;
    opt.min_speed_fraction = 0.0;
    return planKick(w, receiver, v0, opt);
}

std::optional<KickPlan> shoot(const WorldView& w, const Vec2& goal_point) {
    return planKick(w, goal_point, w.params().ball_speed_max);
}

int opponentsInCone(const WorldView& w, const Vec2& from, const Vec2& to, double half_angle_rad,
                    double extra_m) {
    const Vec2 axis = to - from;
    const double len = axis.norm();
    if (len < 1e-6) return 0;
    int n = 0;
    for (const auto& o : w.opponents) {
        const Vec2 rel = o.pos - from;
        const double d = rel.norm();
        if (d > len + extra_m || d < 1e-6) continue;
        const double ang = std::abs(core::normalizeAngle(core::angleOf(rel) - core::angleOf(axis)));
        if (ang <= half_angle_rad) ++n;
    }
    return n;
}

PassReach passReach(const WorldView& w, const Vec2& from, const Vec2& to, double first_speed,
                    int receiver) {
    PassReach r;
    const Vec2 axis = to - from;
    const double len = axis.norm();
    const Vec2 vel = len < 1e-6 ? Vec2::Zero() : Vec2(axis / len * first_speed);
    const wm::InterceptTable t = w.interceptsFor(from, vel, false);
    const int travel = len < 1e-6 ? 0 : ballCyclesToTravel(len, first_speed, w.params().ball_decay);
    r.ball_cycles = travel < 0 ? wm::InterceptTable::kNever : travel;
    r.opponent_cycles = t.opponentCycles();
    if (receiver >= 0 && static_cast<size_t>(receiver) < t.teammates.size())
        r.receiver_cycles = wm::InterceptTable::cycles(t.teammates[static_cast<size_t>(receiver)].cycles);
    return r;
}

bool lineIsClear(const WorldView& w, const Vec2& from, const Vec2& to, double first_speed) {
    const PassReach r = passReach(w, from, to, first_speed, -1);
    return r.opponent_cycles > r.ball_cycles;
}

Vec2 bestShootPoint(const WorldView& w) {
    const double x = core::field::kHalfLength;
    Vec2 best(x, 0.0);
    double best_gap = -1.0;
    for (int i = -6; i <= 6; ++i) {
        const Vec2 p(x, static_cast<double>(i));
        const double to_p = core::angleOf(p - w.ball.pos);
        double gap = kPi;
        for (const auto& o : w.opponents) {
            const Vec2 rel = o.pos - w.ball.pos;
            if (rel.norm() > (p - w.ball.pos).norm() + 1.0) continue;
            gap = std::min(gap, std::abs(core::normalizeAngle(core::angleOf(rel) - to_p)));
        }
        if (gap > best_gap + 1e-9) {
            best_gap = gap;
            best = p;
        }
    }
    return best;
}

namespace {

// The forward direction (-90..90 degrees) whose 30 m line passes farthest from every
// opponent, leaving the pitch counted half; straight ahead on ties.
double roomiestClearDirection(const WorldView& w) {
    double best_dir = 0.0, best_room = -1.0;
    for (int k = -6; k <= 6; ++k) {
        const double dir = k * kPi / 12.0;
        const Vec2 end = w.ball.pos + core::polar(30.0, dir);
        double room = 30.0;
        for (const auto& o : w.opponents) {
            const Vec2 rel = o.pos - w.ball.pos;
            const Vec2 u = core::polar(1.0, dir);
            const double along = std::clamp(rel.dot(u), 0.0, 30.0);
            room = std::min(room, (o.pos - (w.ball.pos + u * along)).norm());
        }
        if (std::abs(end.y()) > core::field::kHalfWidth) room *= 0.5;
        room -= 0.05 * std::abs(k);
        if (room > best_room) {
            best_room = room;
            best_dir = dir;
        }
    }
    return best_dir;
}

}  // namespace

std::optional<KickPlan> clearBall(const WorldView& w) {
    // First choice: one kick, now, that a teammate collects before any opponent.
    KickOptions one;
    one.max_steps = 1;
    std::optional<KickPlan> best;
    double best_value = -1e9;
    for (int k = -6; k <= 6; ++k) {
        const Vec2 target = w.ball.pos + core::polar(40.0, k * kPi / 12.0);
        auto plan = planKick(w, target, w.params().ball_speed_max, one);
        if (!plan || plan->first_speed < 1.0) continue;
        const PushJudgement j = judgePush(w, core::polar(plan->first_speed, k * kPi / 12.0));
        if (j.ours && j.value > best_value) {
            best_value = j.value;
            best = plan;
        }
    }
    if (best) return best;
    // Else as far as possible through the most room: in one kick when an opponent can play
    // the ball next cycle (a second kick would come too late), else at full speed.
    const Vec2 target = w.ball.pos + core::polar(40.0, roomiestClearDirection(w));
    if (w.intercepts().opponentCycles() <= 1) {
        if (auto now = planKick(w, target, w.params().ball_speed_max, one)) return now;
    }
    return planKick(w, target, w.params().ball_speed_max);
}

}  // namespace fuzzball::skills
