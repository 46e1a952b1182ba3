// See body_model.hpp.
#include "skills/body_model.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzball::skills {

using core::kPi;

Vec2 ballPositionAfter(const Vec2& pos, const Vec2& vel, double decay, int cycles) {
    if (cycles <= 0) return pos;
    return pos + vel * ((1.0 - std::pow(decay, cycles)) / (1.0 - decay));
}

int ballCyclesToTravel(double dist_m, double first_speed, double decay) {
    if (dist_m <= 0.0) return 0;
    if (first_speed <= 1e-9) return -1;
    const double x = 1.0 - dist_m * (1.0 - decay) / first_speed;
    if (x <= 0.0) return -1;
    return static_cast<int>(std::ceil(std::log(x) / std::log(decay)));
}

double kickRate(const core::PlayerType& t, const core::ServerParams& sp, double ball_dist_m,
                double ball_dir_rel_rad) {
    const double dist_ball = std::max(0.0, ball_dist_m - t.player_size - sp.ball_size);
    const double dir_diff = std::abs(core::normalizeAngle(ball_dir_rel_rad));
    const double f = 1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / t.kickable_margin;
    return t.kick_power_rate * std::max(0.0, f);
}

double maxKickAccel(const core::PlayerType& t, const core::ServerParams& sp, double ball_dist_m,
                    double ball_dir_rel_rad) {
    return std::min(sp.ball_accel_max,
                    sp.maxpower * kickRate(t, sp, ball_dist_m, ball_dir_rel_rad));
}

double turnEffect(const core::PlayerType& t, double moment_rad, double speed) {
    const double m = std::clamp(moment_rad, -kPi, kPi);
    return m / (1.0 + t.inertia_moment * speed);
}

double momentFor(const core::PlayerType& t, double angle_rad, double speed) {
    return std::clamp(angle_rad * (1.0 + t.inertia_moment * speed), -kPi, kPi);
}

double maxTurnAngle(const core::PlayerType& t, double speed) {
    return kPi / (1.0 + t.inertia_moment * speed);
}

double dashDirRate(const core::ServerParams& sp, double dir_rad) {
    const double a = std::abs(core::rad2deg(core::normalizeAngle(dir_rad)));
    double r;
    if (a <= 90.0) r = sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
    else r = sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0);
    return std::clamp(r, 0.0, 1.0);
}

Vec2 dashAccel(const core::PlayerType& t, const core::ServerParams& sp, double effort,
               double power, double body_rad, double dir_rad) {
    const double p = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
    const double a = std::abs(effort * p * dashDirRate(sp, dir_rad) * t.dash_power_rate);
    return core::polar(std::min(a, sp.player_accel_max), body_rad + dir_rad);
}

ReachEstimate cyclesToReach(const core::PlayerType& t, const core::ServerParams& sp,
                            const Vec2& pos0, const Vec2& vel0, double body_rad, double effort,
                            const Vec2& target, double reach_m, int max_cycles) {
    Vec2 pos = pos0, vel = vel0;
    double body = body_rad;
    ReachEstimate r;
    for (int c = 0; c <= max_cycles; ++c) {
        const Vec2 rel = target - pos;
        const double dist = rel.norm();
        if (dist <= reach_m) {
            r.cycles = c;
            return r;
        }
        // Turn while the target is off to the side by more than the reach allows.
        const double diff = core::normalizeAngle(core::angleOf(rel) - body);
        const double tolerance = std::max(std::asin(std::min(1.0, reach_m / dist)), 0.12);
        if (std::abs(diff) > tolerance && c < max_cycles) {
            const double speed = vel.norm();
            body = core::normalizeAngle(
                body + std::clamp(diff, -maxTurnAngle(t, speed), maxTurnAngle(t, speed)));
            ++r.turns;
        } else {
            vel += dashAccel(t, sp, effort, sp.max_dash_power, body);
            if (vel.norm() > t.player_speed_max) vel *= t.player_speed_max / vel.norm();
        }
        pos += vel;
        vel *= t.player_decay;
    }
    r.cycles = max_cycles + 1;
    return r;
}

int cyclesToReachSimple(const core::PlayerType& t, const Vec2& pos, const Vec2& target,
                        double reach_m) {
    const double d = (target - pos).norm() - reach_m;
    if (d <= 0.0) return 0;
    // From rest: 0.6, 0.84, 0.94 ... approaches the top speed; about 1.5 cycles lost at start.
    const double top = std::min(t.player_speed_max,
                                t.dash_power_rate * 100.0 * t.effort_max / (1.0 - t.player_decay));
    return static_cast<int>(std::ceil(d / std::max(0.1, top))) + 1;
}

}  // namespace fuzzball::skills
