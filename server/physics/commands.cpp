// Effects of the body and neck commands at the moment they are parsed (reference 3.3):
// dash legs, turn, turn_neck, kick, tackle, catch. The one-command-per-cycle and play-mode
// rules are the caller's.
#include <algorithm>
#include <cmath>

#include "core/tackle_rule.hpp"
#include "server/physics/bound.hpp"
#include "server/physics/physics.hpp"
#include "server/physics/random.hpp"

namespace fuzzball::server::physics {

using core::deg2rad;
using core::kEps;
using core::kPi;
using core::normalizeAngle;

namespace {

// The moment arguments of turn / kick / tackle / catch: clamped to [minmoment, maxmoment]°.
double momentRad(const core::ServerParams& sp, double deg) {
    return deg2rad(bound(sp.minmoment, deg, sp.maxmoment));
}

double ballSpeedRate(const BallBody& ball, const core::ServerParams& sp) {
    return 0.5 + 0.5 * (ball.vel.norm() / (sp.ball_speed_max * sp.ball_decay));
}

}  // namespace

double playerRand(const PlayerBody& p, const core::ServerParams& sp) {
    double r = sp.player_rand;
    if (sp.team_actuator_noise) r *= (p.side == Side::Left ? sp.prand_factor_l : sp.prand_factor_r);
    return r;
}

double kickRand(const PlayerBody& p, const core::ServerParams& sp) {
    double r = p.type ? p.type->kick_rand : sp.kick_rand;
    if (sp.team_actuator_noise) r *= (p.side == Side::Left ? sp.kick_rand_factor_l : sp.kick_rand_factor_r);
    return r;
}

void setLegDash(LegCommand& leg, const core::ServerParams& sp, double power, double dir_deg) {
    leg.active = true;
    leg.power = bound(sp.min_dash_power, power, sp.max_dash_power);
    double dir = bound(sp.min_dash_angle, dir_deg, sp.max_dash_angle);
    if (sp.dash_angle_step >= kEps) dir = sp.dash_angle_step * std::rint(dir / sp.dash_angle_step);
    leg.dir_deg = dir;
}

void setDash(PlayerBody& p, const core::ServerParams& sp, double power, double dir_deg) {
    setLegDash(p.left_leg, sp, power, dir_deg);
    setLegDash(p.right_leg, sp, power, dir_deg);
}

void turn(PlayerBody& p, const core::ServerParams& sp, double moment_deg, Rng& rng) {
    const double rand = playerRand(p, sp);
    const double factor = 1.0 + uniform(rng, -rand, rand);
    p.body_pending = normalizeAngle(p.body + factor * momentRad(sp, moment_deg) /
                                                 (1.0 + p.type->inertia_moment * p.vel.norm()));
}

void turnNeck(PlayerBody& p, const core::ServerParams& sp, double moment_deg) {
    const double moment = deg2rad(bound(sp.minneckmoment, moment_deg, sp.maxneckmoment));
    p.neck_pending = bound(deg2rad(sp.minneckang), p.neck + moment, deg2rad(sp.maxneckang));
}

bool ballKickable(const PlayerBody& p, const BallBody& ball, const core::ServerParams& sp) {
    const double area = p.type->kickableArea(sp);
    return (ball.pos - p.pos).squaredNorm() <= area * area;
}

namespace {

struct KickGeometry {
    double dir_diff;   // |ball direction relative to the committed body|, rad
    double dist_ball;  // gap between the player's and the ball's edges
};

KickGeometry kickGeometry(const PlayerBody& p, const BallBody& ball, const core::ServerParams& sp) {
    const Vec2 rel = ball.pos - p.pos;
    KickGeometry g;
    g.dir_diff = std::fabs(normalizeAngle(core::angleOf(rel) - p.body));
    g.dist_ball = rel.norm() - p.type->player_size - sp.ball_size;
    return g;
}

}  // namespace

double kickEffectivePower(const PlayerBody& p, const BallBody& ball, const core::ServerParams& sp,
                          double power) {
    const KickGeometry g = kickGeometry(p, ball, sp);
    power = bound(sp.minpower, power, sp.maxpower);
    return power * p.type->kick_power_rate *
           (1.0 - 0.25 * g.dir_diff / kPi - 0.25 * g.dist_ball / p.type->kickable_margin);
}

double kickMaxRand(const PlayerBody& p, const BallBody& ball, const core::ServerParams& sp,
                   double power) {
    const KickGeometry g = kickGeometry(p, ball, sp);
    power = bound(sp.minpower, power, sp.maxpower);
    const double pos_rate = 0.5 + 0.25 * (g.dir_diff / kPi + g.dist_ball / p.type->kickable_margin);
    return kickRand(p, sp) * (power / sp.maxpower) * (pos_rate + ballSpeedRate(ball, sp));
}

KickOutcome kick(const PlayerBody& p, BallBody& ball, const core::ServerParams& sp, double power,
                 double dir_deg, Rng& rng, Vec2* applied) {
    if (applied) *applied = Vec2(0.0, 0.0);
    if (!ballKickable(p, ball, sp)) return KickOutcome::NotKickable;
    const double eff = kickEffectivePower(p, ball, sp, power);
    Vec2 accel = core::polar(eff, momentRad(sp, dir_deg) + p.body);
    // Both draws happen in this order even when the bound is 0 (the direction is always drawn).
    const double noise_r = uniform(rng, 0.0, kickMaxRand(p, ball, sp, power));
    const double noise_th = uniform(rng, -kPi, kPi);
    accel += core::polar(noise_r, noise_th);
    ball.accel += accel;
    if (applied) *applied = accel;
    return KickOutcome::Kicked;
}

double tackleFailProbability(const PlayerBody& p, const BallBody& ball,
                             const core::ServerParams& sp, bool foul) {
    return core::tackleFailProbability(core::rotate(ball.pos - p.pos, -p.body), sp, foul);
}

TackleOutcome tackle(const PlayerBody& p, BallBody& ball, const core::ServerParams& sp,
                     double dir_deg, bool foul, bool ball_playable, Rng& rng) {
    TackleOutcome out;
    const Vec2 p2b = core::rotate(ball.pos - p.pos, -p.body);
    const double dist = p2b.x() > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
    if (std::fabs(dist) <= 1.0e-5) return out;  // no draw: fails at once

    out.fail_probability = tackleFailProbability(p, ball, sp, foul);
    if (out.fail_probability >= 1.0) return out;
    out.success = bernoulli(rng, 1.0 - out.fail_probability);
    if (!out.success || !ball_playable) return out;

    Vec2 accel = core::tackleAccel(p2b, p.body, momentRad(sp, dir_deg), sp);

    const double pos_rate = 0.5 + 0.5 * (1.0 - out.fail_probability);
    const double power_rate = 1.0;  // the v12+ model always uses full rate
    const double max_rand =
        kickRand(p, sp) * sp.tackle_rand_factor * power_rate * (pos_rate + ballSpeedRate(ball, sp));
    const double noise_r = uniform(rng, 0.0, max_rand);
    const double noise_th = uniform(rng, -kPi, kPi);
    accel += core::polar(noise_r, noise_th);

    ball.accel += accel;
    out.ball_pushed = true;
    out.accel = accel;
    return out;
}

CatchOutcome goalieCatch(PlayerBody& goalie, BallBody& ball, const core::ServerParams& sp,
                         double dir_deg, Rng& rng) {
    const double dir = bound(sp.min_catch_angle, dir_deg, sp.max_catch_angle);
    const double catch_angle = goalie.body + momentRad(sp, dir);
    const double delta = sp.catchable_area_l * (goalie.type->catchable_area_l_stretch - 1.0);
    const double l_max = sp.catchable_area_l + delta;
    const double l_min = sp.catchable_area_l - delta;

    // Rectangles of length l from the goalie along the catch direction, width w centred on it
    // (edges computed as centre -/+ half size, inclusive, as the server's area test).
    const Vec2 rel = core::rotate(ball.pos - goalie.pos, -catch_angle);
    const double half_w = sp.catchable_area_w * 0.5;
    auto inside = [&](double len) {
        return rel.x() >= len * 0.5 - len * 0.5 && rel.x() <= len * 0.5 + len * 0.5 &&
               rel.y() >= -half_w && rel.y() <= half_w;
    };
    if (!inside(l_max)) return CatchOutcome::OutOfReach;

    double prob = sp.catch_probability;
    if (!inside(l_min)) {
        prob = sp.catch_probability - sp.catch_probability * ((rel.x() - l_min) / (l_max - l_min));
        prob = std::min(std::max(0.0, prob), 1.0);
    }
    if (bernoulli(rng, prob)) {
        Vec2 jump = ball.pos - goalie.pos;
        const double mag = jump.norm() - (sp.ball_size + goalie.type->player_size);
        jump *= mag / std::max(jump.norm(), kEps);
        goalie.pos += jump;
        goalie.body_pending = core::angleOf(jump);
        goalie.vel = Vec2(0.0, 0.0);
        // The referee's free-kick award stops the ball in the same cycle; do it here so
        // a caller without that referee step sees the same state.
        ball.vel = Vec2(0.0, 0.0);
        ball.accel = Vec2(0.0, 0.0);
        return CatchOutcome::Caught;
    }

    // Punch: mirror the ball's velocity component along the catch direction.
    Vec2 v = core::rotate(ball.vel, -catch_angle);
    v.x() = -v.x();
    v = core::rotate(v, catch_angle);
    ball.accel += v - ball.vel;
    return CatchOutcome::Missed;
}

}  // namespace fuzzball::server::physics
