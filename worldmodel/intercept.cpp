// Intercept cycle estimates; see intercept.hpp.
#include "worldmodel/intercept.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fuzzball::wm {

namespace {

// One full dash along the current direction: the server's accel, speed cap and decay.
struct Runner {
    double speed;  // post-decay speed along the run direction
    double accel;
    double speed_max;
    double decay;
    double dist = 0.0;
    void step() {
        double v = std::min(speed + accel, speed_max);
        dist += v;
        speed = v * decay;
    }
};

// Turns before the body points within reach of the ball (or 12 degrees) of it: each turn
// turns at most 180 / (1 + inertia_moment * speed) degrees, the speed decaying meanwhile.
int turnCycles(const InterceptQuery& q, const core::PlayerType& type, const Vec2& to_ball,
               double speed) {
    const double dist = std::max(to_ball.norm(), 1e-6);
    const double allowed =
        std::max(std::asin(std::min(1.0, q.control_radius / dist)), core::deg2rad(12.0));
    double off = std::abs(core::normalizeAngle(core::angleOf(to_ball) - *q.body_rad)) - allowed;
    int turns = 0;
    while (off > 0.0 && turns < 4) {
        off -= core::kPi / (1.0 + type.inertia_moment * speed);
        speed *= type.player_decay;
        ++turns;
    }
    return turns;
}

// The meeting with something at `pos` moving by `vel`, which decays by `decay` a cycle.
InterceptResult meet(const InterceptQuery& q, const core::PlayerType& type,
                     const core::ServerParams& sp, const Vec2& pos, const Vec2& vel,
                     double decay, int max_cycles) {
    InterceptResult res;
    const double accel = sp.maxpower * type.dash_power_rate * q.effort;
    Vec2 bpos = pos;
    Vec2 bvel = vel;
    // The player's own drift if it did nothing: sum of its decaying velocity.
    Vec2 drift = Vec2::Zero();
    Vec2 pvel = q.vel;
    // run[m]: distance after m full dashes from rest.
    std::vector<double> run(static_cast<size_t>(std::max(max_cycles, 0)) + 1, 0.0);
    {
        Runner r{0.0, accel, type.player_speed_max, type.player_decay};
        for (size_t m = 1; m < run.size(); ++m) {
            r.step();
            run[m] = r.dist;
        }
    }
    for (int n = 0; n <= max_cycles; ++n) {
        const Vec2 self_at = q.pos + drift;
        const Vec2 to_ball = bpos - self_at;
        const double gap = to_ball.norm() - q.control_radius;
        if (gap <= 0.0) {
            res.cycles = n;
            res.point = bpos;
            return res;
        }
        const int turn = q.body_rad ? turnCycles(q, type, to_ball, q.vel.norm()) : 0;
        if (n - turn > 0) {
            if (run[static_cast<size_t>(n - turn)] >= gap) {
                res.cycles = n;
                res.point = bpos;
                return res;
            }
        }
        bpos += bvel;
        bvel *= decay;
        drift += pvel;
        pvel *= type.player_decay;
    }
    return res;
}

}  // namespace

double dashDistance(const core::PlayerType& type, const core::ServerParams& sp, double effort,
                    double speed0, int n) {
    Runner r{speed0, sp.maxpower * type.dash_power_rate * effort, type.player_speed_max,
             type.player_decay};
    for (int i = 0; i < n; ++i) r.step();
    return r.dist;
}

InterceptResult interceptCycles(const InterceptQuery& q, const core::PlayerType& type,
                                const core::ServerParams& sp, const Vec2& ball_pos,
                                const Vec2& ball_vel, int max_cycles) {
    return meet(q, type, sp, ball_pos, ball_vel, sp.ball_decay, max_cycles);
}

InterceptResult interceptPath(const InterceptQuery& q, const core::PlayerType& type,
                              const core::ServerParams& sp, const Vec2& start, const Vec2& vel,
                              int max_cycles) {
    return meet(q, type, sp, start, vel, 1.0, max_cycles);
}

}  // namespace fuzzball::wm
