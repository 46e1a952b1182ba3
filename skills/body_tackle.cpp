// See body_tackle.hpp.
#include "skills/body_tackle.hpp"

#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "core/tackle_rule.hpp"
#include "skills/ball_push.hpp"

namespace fuzzball::skills {

namespace {

// The ball relative to self, in the body frame.
Vec2 ballInBodyFrame(const WorldView& w) { return core::rotate(w.ball.pos - w.self.pos, -w.self.body_rad); }

bool tackleThroughAllowed(const WorldView& w, TackleThrough through) {
    switch (through) {
        case TackleThrough::Never: return false;
        case TackleThrough::Always: return true;
        case TackleThrough::OutsideOurArea:
            return !core::field::inOurPenaltyArea(w.ball.pos);
    }
    return false;
}

}  // namespace

double tackleProbability(const WorldView& w) {
    if (!w.ball.known) return 0.0;
    return std::clamp(1.0 - core::tackleFailProbability(ballInBodyFrame(w), w.params(), false), 0.0, 1.0);
}

Vec2 ballVelocityAfterTackle(const WorldView& w, double dir_rel) {
    const auto& sp = w.params();
    Vec2 v = w.ball.vel + core::tackleAccel(ballInBodyFrame(w), w.self.body_rad, dir_rel, sp);
    if (v.norm() > sp.ball_speed_max) v = v.normalized() * sp.ball_speed_max;
    return v;
}

bool opponentInTackleLine(const WorldView& w) {
    const Vec2 seg = w.ball.pos - w.self.pos;
    const double len = seg.norm();
    if (len < 1e-6) return false;
    const Vec2 u = seg / len;
    for (const auto& o : w.opponents) {
        const Vec2 rel = o.pos - w.self.pos;
        const double along = rel.dot(u);
        if (along <= 0.0 || along >= len) continue;
        if ((rel - u * along).norm() < 2.0 * w.type().player_size) return true;
    }
    return false;
}

std::optional<TacklePlan> planTackle(const WorldView& w, double min_probability, TackleThrough through) {
    const double p = tackleProbability(w);
    if (p < min_probability || (opponentInTackleLine(w) && !tackleThroughAllowed(w, through)))
        return std::nullopt;
    std::optional<TacklePlan> best;
    double best_value = -1e9;
    for (int k = -12; k <= 12; ++k) {
        const double dir_rel = k * core::kPi / 12.0;
        const Vec2 v = ballVelocityAfterTackle(w, dir_rel);
        if (v.x() < 0.0 && w.ball.pos.x() < 0.0) continue;  // never toward our own goal
        const double value = judgePush(w, v).value;
        if (value > best_value) {
            best_value = value;
            best = TacklePlan{core::cmd::Tackle{core::rad2deg(dir_rel), std::nullopt}, p, v};
        }
    }
    return best;
}

}  // namespace fuzzball::skills
