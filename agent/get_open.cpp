// See get_open.hpp.
#include "agent/get_open.hpp"

#include <algorithm>
#include <cmath>

#include "agent/formation.hpp"
#include "core/field.hpp"
#include "skills/body_model.hpp"

namespace fuzzball::agent {

namespace {

// A spot's worth: the margin by which self, standing there, gets a pass from the ball
// before every opponent (rated without turns, as the passer rates his receivers; capped,
// since beyond a few cycles a pass is as safe as it gets), plus the ground it gains, less the
// way from the formation point. `at` is the view with self moved to the spot.
double spotValue(const Formation& f, const skills::OptionParams& pass, skills::WorldView& at,
                 const Vec2& spot, const Vec2& target) {
    const core::ServerParams& sp = at.params();
    at.self.pos = spot;
    const Vec2 axis = spot - at.ball.pos;
    const double dist = axis.norm();
    const double v0 = std::min(sp.ball_speed_max, skills::firstSpeedFor(dist, pass.pass_end_speed, sp.ball_decay));
    const wm::InterceptTable t = at.interceptsFor(at.ball.pos, axis / std::max(dist, 1e-9) * v0, true);
    const int margin =
        std::min(t.opponentCycles() - wm::InterceptTable::cycles(t.self_cycles_unturned), f.open_margin_cap_cycles);
    return margin + f.open_forward_per_m * (spot.x() - target.x()) -
           f.open_cost_per_m * (spot - target).norm();
}

bool usableSpot(const Formation& f, const skills::OptionParams& pass, const skills::WorldView& w,
                const Vec2& spot, std::optional<double> offside_x) {
    if (std::abs(spot.x()) > core::field::kHalfLength - 1.0 ||
        std::abs(spot.y()) > core::field::kHalfWidth - 1.0)
        return false;
    if (offside_x && spot.x() > *offside_x - f.onside_margin_m) return false;
    const double dist = (spot - w.ball.pos).norm();
    return dist > pass.pass_min_m + 1.0 && dist < pass.pass_max_m;
}

}  // namespace

Vec2 openPoint(const Formation& f, const skills::OptionParams& pass, const skills::WorldView& w,
               const Vec2& target, std::optional<double> offside_x) {
    if (f.open_radius_m <= 0.0 || !w.ball.known) return target;
    if ((target - w.ball.pos).norm() > f.open_max_ball_dist_m) return target;
    skills::WorldView at = w;
    at.self.vel = Vec2::Zero();
    at.teammates.clear();
    Vec2 best = target;
    double best_value = usableSpot(f, pass, w, target, offside_x)
                            ? spotValue(f, pass, at, target, target)
                            : -1e9;
    for (const double r : {0.5 * f.open_radius_m, f.open_radius_m}) {
        for (int k = 0; k < 8; ++k) {
            const Vec2 spot = target + core::polar(r, k * core::kPi / 4.0);
            if (!usableSpot(f, pass, w, spot, offside_x)) continue;
            const double v = spotValue(f, pass, at, spot, target);
            if (v > best_value + 1e-9) {
                best_value = v;
                best = spot;
            }
        }
    }
    return best;
}

}  // namespace fuzzball::agent
