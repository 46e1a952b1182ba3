// Step part 1: the bipedal dash model of rcssserver 19 (reference 3.3, leg.cpp): each leg's
// stamina share becomes an acceleration, the mean pushes the player, the difference along
// the body turns him.
#include <algorithm>
#include <cmath>

#include "server/physics/bound.hpp"
#include "server/physics/physics.hpp"
#include "server/physics/random.hpp"

namespace fuzzball::server::physics {

double dashDirRate(const core::ServerParams& sp, double dir_deg) {
    const double a = std::fabs(dir_deg);
    const double rate = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) *
                                                           (1.0 - (a - 90.0) / 90.0)
                                 : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
    return bound(0.0, rate, 1.0);
}

namespace {

double legStamina(double power) {
    return power < 0.0 ? -power : power * 0.5;
}

Vec2 legAccel(const PlayerBody& p, const LegCommand& leg, const core::ServerParams& sp,
              double consumed) {
    const double power =
        bound(sp.min_dash_power, leg.power < 0.0 ? -consumed : consumed * 2.0, sp.max_dash_power);
    double mag =
        std::fabs(p.effort * power * dashDirRate(sp, leg.dir_deg) * p.type->dash_power_rate);
    if (p.pos.y() < 0.0) {
        mag /= (p.side == Side::Left ? sp.slowness_on_top_for_left_team : sp.slowness_on_top_for_right_team);
    }
    Vec2 a = core::polar(mag, core::normalizeAngle(p.body + core::deg2rad(leg.dir_deg)));
    if (power < 0.0) a = -a;
    return a;
}

}  // namespace

bool applyLegs(PlayerBody& p, const core::ServerParams& sp, Rng& rng) {
    const bool dashed = p.left_leg.active || p.right_leg.active;
    const LegCommand left = p.left_leg.active ? p.left_leg : LegCommand{};
    const LegCommand right = p.right_leg.active ? p.right_leg : LegCommand{};
    p.left_leg = LegCommand{};
    p.right_leg = LegCommand{};
    if (!dashed) return false;

    double left_c = legStamina(left.power);
    double right_c = legStamina(right.power);
    double consumed = left_c + right_c;
    if (consumed < 1.0e-5) return true;

    consumed = std::min(consumed, p.stamina + p.type->extra_stamina);
    // The server rescales the right leg with the already rescaled left share in the
    // denominator; with limited stamina the legs differ and the player turns (the
    // recordings show it: stamina_long from step 144).
    left_c = consumed * left_c / (left_c + right_c);
    right_c = consumed * right_c / (left_c + right_c);

    const Vec2 accel_l = legAccel(p, left, sp, left_c);
    const Vec2 accel_r = legAccel(p, right, sp, right_c);
    const Vec2 unit = core::polar(1.0, p.body);
    const Vec2 vel_l = p.vel + accel_l;
    const Vec2 vel_r = p.vel + accel_r;
    const Vec2 mean = (vel_r + vel_l) / 2.0;
    p.accel += mean - p.vel;

    // The server tests the left leg (twice) for the rotation: a right-leg-only dash does not turn.
    if (left.active) {
        const double omega = (unit.dot(vel_l) - unit.dot(vel_r)) / (p.type->player_size * 2.0);
        const double rand = playerRand(p, sp);
        p.body_pending = core::normalizeAngle(p.body + (1.0 + uniform(rng, -rand, rand)) * omega);
    }
    p.stamina = std::max(0.0, p.stamina - consumed);
    return true;
}

}  // namespace fuzzball::server::physics
