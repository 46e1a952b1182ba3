// One object's update in a simulation step (rcssserver MPObject::_inc, reference 4.2), the
// before-kick-off freeze, the weather, and the held-ball placement.
#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "server/physics/goal_posts.hpp"
#include "server/physics/physics.hpp"
#include "server/physics/random.hpp"

namespace fuzzball::server::physics {

using core::kEps;
using core::kPi;

namespace {

struct Limits {
    double max_accel;
    double max_speed;
    double rand;
    double weight;
    double decay;
    double size;
};

// Everything of _inc up to the position update; `commit` runs where the server commits angles.
template <class Commit>
PostStep integrate(Vec2& vel, Vec2& accel, const Vec2& pos, const Limits& lim, const Wind& wind,
                   Rng& rng, const core::ServerParams& sp, Commit commit) {
    if (accel.x() != 0.0 || accel.y() != 0.0) {
        const double a = accel.norm();
        if (a > lim.max_accel) accel *= lim.max_accel / a;
        vel += accel;
        const double v = vel.norm();
        if (v > lim.max_speed) vel *= lim.max_speed / v;
    }
    commit();
    // Noise bound from the speed after the acceleration; the direction is always drawn.
    const double noise_r = uniform(rng, 0.0, lim.rand * vel.norm());
    const double noise_th = uniform(rng, -kPi, kPi);
    vel += core::polar(noise_r, noise_th);
    if (wind.rand >= kEps) {
        const double speed = vel.norm();
        const double scale = lim.weight * 10000.0;  // rcssserver's WIND_WEIGHT
        const double wx = speed * (wind.vector.x() + uniform(rng, -wind.rand, wind.rand)) / scale;
        const double wy = speed * (wind.vector.y() + uniform(rng, -wind.rand, wind.rand)) / scale;
        vel += Vec2(wx, wy);
    } else {
        // The server adds a zero wind vector: a -0.0 left by the noise turns into +0.0, which
        // decides directions printed as 180 or -180 (sense_body speed after a collision).
        vel += Vec2(0.0, 0.0);
    }
    return stepWithPosts(pos, vel, lim.size, sp, rng);
}

double slowness(const PlayerBody& p, const core::ServerParams& sp) {
    if (p.pos.y() >= 0.0) return 1.0;
    return p.side == Side::Left ? sp.slowness_on_top_for_left_team : sp.slowness_on_top_for_right_team;
}

}  // namespace

Wind makeWind(const core::ServerParams& sp, Rng& rng) {
    Wind w;
    if (sp.wind_none) return w;
    if (sp.wind_random) {
        const double force = uniform(rng, 0.0, 100.0);
        const double dir = uniform(rng, -kPi, kPi);
        w.vector = core::polar(force, dir);
        w.rand = uniform(rng, 0.0, 0.5);
        return w;
    }
    w.vector = core::polar(sp.wind_force, core::deg2rad(sp.wind_dir));
    w.rand = sp.wind_rand;
    return w;
}

namespace {

Wind fixedWind(const core::ServerParams& sp) {
    Wind w;
    if (sp.wind_none || sp.wind_random) return w;
    w.vector = core::polar(sp.wind_force, core::deg2rad(sp.wind_dir));
    w.rand = sp.wind_rand;
    return w;
}

}  // namespace

void movePlayer(PlayerBody& p, const core::ServerParams& sp, const Wind& wind, Rng& rng,
                bool* post_collision) {
    const double slow = slowness(p, sp);
    const Limits lim{sp.player_accel_max * slow, p.type->player_speed_max * slow,
                     playerRand(p, sp),          sp.player_weight,
                     p.type->player_decay,       p.type->player_size};
    const PostStep s = integrate(p.vel, p.accel, p.pos, lim, wind, rng, sp, [&p] {
        p.body = p.body_pending;
        p.neck = p.neck_pending;
    });
    p.pos = s.pos;
    p.vel = s.vel * lim.decay;
    p.accel = Vec2(0.0, 0.0);
    if (post_collision) *post_collision = s.collided;
}

void movePlayer(PlayerBody& p, const core::ServerParams& sp, Rng& rng, bool* post_collision) {
    movePlayer(p, sp, fixedWind(sp), rng, post_collision);
}

void moveBall(BallBody& b, const core::ServerParams& sp, const Wind& wind, Rng& rng) {
    const Limits lim{sp.ball_accel_max, sp.ball_speed_max, sp.ball_rand,
                     sp.ball_weight,    sp.ball_decay,     sp.ball_size};
    const PostStep s = integrate(b.vel, b.accel, b.pos, lim, wind, rng, sp, [] {});
    b.pos = s.pos;
    b.vel = s.vel * lim.decay;
    b.accel = Vec2(0.0, 0.0);
}

void moveBall(BallBody& b, const core::ServerParams& sp, Rng& rng) {
    moveBall(b, sp, fixedWind(sp), rng);
}

void freezePlayer(PlayerBody& p) {
    p.body = p.body_pending;
    p.neck = p.neck_pending;
    p.vel = Vec2(0.0, 0.0);
    p.accel = Vec2(0.0, 0.0);
}

bool keepInField(PlayerBody& p) {
    const double max_x = core::field::kHalfLength + core::field::kMargin;
    const double max_y = core::field::kHalfWidth + core::field::kMargin;
    const double x = p.pos.x(), y = p.pos.y();
    if (x >= -max_x && x <= max_x && y >= -max_y && y <= max_y) return false;
    // The nearest edge: the vertical ones if the player is nearer to them than to the
    // horizontal ones, with the other coordinate clamped.
    const double to_v = std::min(std::fabs(x + max_x), std::fabs(x - max_x));
    const double to_h = std::min(std::fabs(y + max_y), std::fabs(y - max_y));
    if (to_v < to_h) {
        p.pos = Vec2(std::fabs(x + max_x) < std::fabs(x - max_x) ? -max_x : max_x,
                     std::clamp(y, -max_y, max_y));
    } else {
        p.pos = Vec2(std::clamp(x, -max_x, max_x),
                     std::fabs(y + max_y) < std::fabs(y - max_y) ? -max_y : max_y);
    }
    return true;
}

void placeHeldBall(const PlayerBody& goalie, BallBody& ball, const core::ServerParams& sp) {
    ball.pos = goalie.pos + core::polar(goalie.type->player_size + sp.ball_size, goalie.body);
}

}  // namespace fuzzball::server::physics
