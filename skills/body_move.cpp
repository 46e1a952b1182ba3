// See body_move.hpp.
#include "skills/body_move.hpp"

#include <algorithm>
#include <cmath>

#include "skills/body_model.hpp"

namespace fuzzball::skills {

std::optional<BodyCommand> turnToAngle(const WorldView& w, double dir_rad, double tolerance_rad) {
    const double diff = core::normalizeAngle(dir_rad - w.self.body_rad);
    if (std::abs(diff) <= tolerance_rad) return std::nullopt;
    return turnCommand(momentFor(w.type(), diff, w.self.vel.norm()));
}

std::optional<BodyCommand> turnToPoint(const WorldView& w, const Vec2& point, double tolerance_rad) {
    const Vec2 rel = point - w.self.pos;
    if (rel.norm() < 1e-6) return std::nullopt;
    return turnToAngle(w, core::angleOf(rel), tolerance_rad);
}

double staminaAwarePower(const WorldView& w, double wanted, double reserve) {
    const double stamina = w.self.stamina;
    if (stamina >= reserve + wanted) return wanted;
    // At the reserve spend no more than the recovery per cycle (a forward dash costs its power:
    // two legs of P/2 each in the bipedal model).
    // An exhausted stamina capacity recovers nothing.
    const double recovery = w.self.capacity > 0.0 ? w.type().stamina_inc_max * w.self.recovery : 0.0;
    // With no reserve, the type's extra_stamina may be borrowed too (the server lets a dash
    // spend stamina + extra_stamina), so even an exhausted player still moves.
    const double borrow = reserve <= 0.0 ? w.type().extra_stamina : 0.0;
    const double affordable = std::max(0.0, stamina - reserve) + recovery + borrow;
    return std::clamp(std::min(wanted, affordable), 0.0, wanted);
}

double capacityPower(const WorldView& w, double reserve) {
    const core::ServerParams& sp = w.params();
    const int game = sp.half_time * 10 * std::max(1, sp.nr_normal_halfs);
    const double left = std::max(100, game - w.time);
    return (w.self.capacity + std::max(0.0, w.self.stamina - reserve)) / left;
}

namespace {

// Full power, or (stop_at_target) braked so that the speed after this dash, left to decay,
// carries the player about to the target and not past it; then within the stamina reserve.
// `along_v`: the speed toward the target now; `dir_rate`: the dash direction's rate.
double brakedDashPower(const WorldView& w, double dist, double along_v, double dir_rate,
                       const GoToOptions& opt) {
    double power = opt.max_power;
    if (opt.stop_at_target) {
        const core::PlayerType& t = w.type();
        const double wanted_v = (dist - opt.dist_tolerance_m * 0.5) * (1.0 - t.player_decay);
        const double accel_needed = std::max(0.0, wanted_v - along_v);
        const double rate = t.dash_power_rate * w.self.effort * dir_rate;
        power = std::min(power, accel_needed / std::max(1e-6, rate));
    }
    return staminaAwarePower(w, power, opt.stamina_reserve);
}

}  // namespace

std::optional<BodyCommand> goToPoint(const WorldView& w, const Vec2& target, const GoToOptions& opt) {
    const core::PlayerType& t = w.type();
    const core::ServerParams& sp = w.params();
    // Where inertia alone takes us: aim from there, so a running player does not overshoot.
    const Vec2 drift = w.self.pos + w.self.vel * (1.0 / (1.0 - t.player_decay)) * t.player_decay;
    const Vec2 rel = target - w.self.pos;
    const double dist = rel.norm();
    if (dist <= opt.dist_tolerance_m) return std::nullopt;
    const Vec2 rel_drift = target - drift;
    if (opt.stop_at_target && rel_drift.norm() <= opt.dist_tolerance_m * 0.5 &&
        rel_drift.dot(rel) <= 0.0)
        return std::nullopt;  // the current speed carries us there

    const double diff = core::normalizeAngle(core::angleOf(rel) - w.self.body_rad);
    // Short distance behind: back dash instead of a turn (a turn plus dashes costs more).
    const bool back = opt.allow_back_dash && dist < 3.0 && std::abs(diff) > core::kPi * 0.75;
    const double tol = std::max(opt.angle_tolerance_rad,
                                std::asin(std::min(1.0, opt.dist_tolerance_m / dist)));
    if (!back && std::abs(diff) > tol) return turnToAngle(w, core::angleOf(rel), 0.0);

    const Vec2 dir = back ? Vec2(-std::cos(w.self.body_rad), -std::sin(w.self.body_rad))
                          : Vec2(std::cos(w.self.body_rad), std::sin(w.self.body_rad));
    const double power = brakedDashPower(w, dist, w.self.vel.dot(dir), back ? sp.back_dash_rate : 1.0, opt);
    if (power < 1.0) return std::nullopt;
    if (back) return dashCommand(power, core::kPi);
    // Steer only near the target (a side component costs acceleration) and only when the
    // straight run would pass it by more than the tolerance.
    if (opt.steer_dash && dist < opt.steer_within_m &&
        dist * std::abs(std::sin(diff)) > opt.dist_tolerance_m) {
        // A side component costs acceleration (dashDirRate): ask for that much more power.
        const double rate = std::max(0.5, dashDirRate(sp, diff));
        return dashCommand(std::min(opt.max_power, power / rate), diff);
    }
    return dashCommand(power);
}

std::optional<BodyCommand> goToPointFacing(const WorldView& w, const Vec2& target, const Vec2& face,
                                           double face_tolerance_rad, const GoToOptions& opt) {
    const Vec2 rel = target - w.self.pos;
    const double dist = rel.norm();
    if (dist <= opt.dist_tolerance_m) return std::nullopt;
    const double face_diff = core::normalizeAngle(core::angleOf(face - w.self.pos) - w.self.body_rad);
    if (std::abs(face_diff) > face_tolerance_rad) return turnToAngle(w, core::angleOf(face - w.self.pos), 0.0);
    const double dir = core::normalizeAngle(core::angleOf(rel) - w.self.body_rad);
    const double power = brakedDashPower(w, dist, w.self.vel.dot(rel / dist), dashDirRate(w.params(), dir), opt);
    if (power < 1.0) return std::nullopt;
    return dashCommand(power, dir);
}

}  // namespace fuzzball::skills
