// See body_kick.hpp. The search: the ball state (position, velocity) and the kicker's
// predicted position step by step (the kicker does not dash while kicking, so it drifts with
// its decaying velocity); at each step either the final kick toward the target or a kick to
// one of a fixed set of spots around the kicker, depth-first up to max_steps.
#include "skills/body_kick.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "skills/body_model.hpp"

namespace fuzzball::skills {

namespace {

struct KickState {
    Vec2 ball;
    Vec2 ball_vel;
    Vec2 self;      // kicker's position at this step
    Vec2 self_vel;  // kicker's velocity at this step
};

struct Ctx {
    const WorldView& w;
    const core::PlayerType& t;
    const core::ServerParams& sp;
    Vec2 target;
    double speed;  // wanted first speed
    double body;
    double min_sep;  // ball centre to kicker centre, no collision
    double max_r;    // keep the ball this close (kickable area minus a noise margin)
};

// The best first speed toward the target one kick can give from s, and the acceleration.
double bestSpeed(const Ctx& c, const KickState& s, Vec2* accel) {
    const Vec2 rel = s.ball - s.self;
    const double amax = maxKickAccel(c.t, c.sp, rel.norm(), core::angleOf(rel) - c.body);
    const Vec2 to = c.target - s.ball;
    if (to.norm() < 1e-9 || amax <= 0.0) return 0.0;
    const Vec2 u = to.normalized();
    const double uv = u.dot(s.ball_vel);
    const double disc = uv * uv - s.ball_vel.squaredNorm() + amax * amax;
    if (disc < 0.0) return 0.0;
    double v = std::min({uv + std::sqrt(disc), c.sp.ball_speed_max, c.speed});
    if (v <= 0.0) return 0.0;
    // The ball must not end its step inside the kicker (who drifts on meanwhile).
    const Vec2 end = s.ball + u * v;
    if ((end - (s.self + s.self_vel)).norm() < c.min_sep) return 0.0;
    *accel = u * v - s.ball_vel;
    return v;
}

struct Found {
    double speed = 0.0;
    int steps = 0;
    Vec2 first_accel{0.0, 0.0};
    Vec2 first_ball_next{0.0, 0.0};
};

// Relative spots (kicker frame rotated by the body) where an intermediate kick may put the ball.
std::vector<Vec2> spots(const Ctx& c) {
    std::vector<Vec2> out;
    const double r_min = c.min_sep + 0.1;
    const double r_max = c.max_r;
    if (r_max <= r_min) return out;
    const std::array<double, 3> fr{0.0, 0.5, 1.0};
    for (double f : fr) {
        const double r = r_min + f * (r_max - r_min);
        for (int k = 0; k < 12; ++k) {
            const double a = c.body + k * core::kPi / 6.0;
            out.push_back(core::polar(r, a));
        }
    }
    return out;
}

void search(const Ctx& c, const std::vector<Vec2>& rel_spots, const KickState& s, int depth,
            int max_depth, Found& best, Vec2 first_accel, Vec2 first_next, bool first) {
    Vec2 a;
    const double v = bestSpeed(c, s, &a);
    const int steps = depth + 1;
    const bool better = v > best.speed + 1e-6 ||
                        (std::abs(v - best.speed) <= 1e-6 && best.steps > steps);
    if (v > 0.0 && better) {
        best.speed = v;
        best.steps = steps;
        best.first_accel = first ? a : first_accel;
        best.first_ball_next = first ? Vec2(s.ball + s.ball_vel + a) : first_next;
    }
    if (best.speed >= c.speed - 1e-6 && best.steps <= steps) return;  // cannot improve here
    if (depth + 1 >= max_depth) return;
    const Vec2 rel = s.ball - s.self;
    const double amax = maxKickAccel(c.t, c.sp, rel.norm(), core::angleOf(rel) - c.body);
    const Vec2 self_next = s.self + s.self_vel;
    const Vec2 self_vel_next = s.self_vel * c.t.player_decay;
    for (const Vec2& spot : rel_spots) {
        const Vec2 p1 = self_next + spot;
        const Vec2 vel1 = p1 - s.ball;  // the ball moves by its velocity, then decays
        const Vec2 acc = vel1 - s.ball_vel;
        if (acc.norm() > amax || vel1.norm() > c.sp.ball_speed_max) continue;
        KickState n{p1, vel1 * c.sp.ball_decay, self_next, self_vel_next};
        search(c, rel_spots, n, depth + 1, max_depth, best, first ? acc : first_accel,
               first ? p1 : first_next, false);
        if (best.speed >= c.speed - 1e-6 && best.steps <= depth + 2) return;
    }
}

}  // namespace

std::optional<KickPlan> planKick(const WorldView& w, const Vec2& target, double first_speed,
                                 const KickOptions& opt) {
    if (!w.ballKickable()) return std::nullopt;
    const core::PlayerType& t = w.type();
    const core::ServerParams& sp = w.params();
    Ctx c{w, t, sp, target, std::min(first_speed, sp.ball_speed_max), w.self.body_rad,
          t.player_size + sp.ball_size + 0.05, w.kickableArea() - 0.15};
    const KickState s0{w.ball.pos, w.ball.vel, w.self.pos, w.self.vel};
    Found best;
    search(c, spots(c), s0, 0, std::max(1, opt.max_steps), best, Vec2::Zero(), Vec2::Zero(), true);
    if (best.steps == 0 || best.speed <= 0.0) return std::nullopt;
    if (best.speed < c.speed * opt.min_speed_fraction) return std::nullopt;
    const Vec2 rel = w.ball.pos - w.self.pos;
    const double rate = kickRate(t, sp, rel.norm(), core::angleOf(rel) - w.self.body_rad);
    if (rate <= 0.0) return std::nullopt;
    const double power = std::min(sp.maxpower, best.first_accel.norm() / rate);
    KickPlan plan{kickCommand(power, core::angleOf(best.first_accel) - w.self.body_rad),
                  best.steps, best.speed, best.speed >= c.speed - 1e-6, best.first_ball_next};
    return plan;
}

std::optional<KickPlan> kickToPoint(const WorldView& w, const Vec2& target, double end_speed,
                                    const KickOptions& opt) {
    const double dist = (target - w.ball.pos).norm();
    const double v0 = firstSpeedFor(dist, std::max(0.0, end_speed), w.params().ball_decay);
    return planKick(w, target, v0, opt);
}

double oneKickMaxSpeed(const WorldView& w, const Vec2& target) {
    KickOptions opt;
    opt.max_steps = 1;
    auto p = planKick(w, target, w.params().ball_speed_max, opt);
    return p ? p->first_speed : 0.0;
}

}  // namespace fuzzball::skills
