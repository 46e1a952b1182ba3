// See body_intercept.hpp.
#include "skills/body_intercept.hpp"

#include <algorithm>

#include "skills/body_model.hpp"
#include "skills/body_move.hpp"

namespace fuzzball::skills {

namespace {

// The ball leaves the pitch or comes to rest: after that the interception point is fixed.
Vec2 ballAt(const WorldView& w, int c) {
    return ballPositionAfter(w.ball.pos, w.ball.vel, w.params().ball_decay, c);
}

}  // namespace

InterceptPlan selfIntercept(const WorldView& w, int horizon) {
    InterceptPlan plan;
    if (!w.ball.known) return plan;
    const core::PlayerType& t = w.type();
    // Aim to get the ball well inside the kickable area so noise does not leave it outside.
    const double reach = std::max(0.3, w.kickableArea() - 0.25);
    for (int c = 0; c <= horizon; ++c) {
        const Vec2 b = ballAt(w, c);
        const ReachEstimate r = cyclesToReach(t, w.params(), w.self.pos, w.self.vel,
                                              w.self.body_rad, w.self.effort, b, reach, c);
        if (r.cycles <= c) {
            plan.cycles = c;
            plan.point = b;
            plan.reachable = true;
            return plan;
        }
    }
    plan.point = ballAt(w, horizon);
    return plan;
}

InterceptPlan playerIntercept(const WorldView& w, const Vec2& pos, int horizon) {
    InterceptPlan plan;
    if (!w.ball.known) return plan;
    const core::PlayerType& t = w.type();  // unknown types: assume ours (a fair guess)
    const double reach = w.kickableArea();
    for (int c = 0; c <= horizon; ++c) {
        const Vec2 b = ballAt(w, c);
        if (cyclesToReachSimple(t, pos, b, reach) <= c) {
            plan.cycles = c;
            plan.point = b;
            plan.reachable = true;
            return plan;
        }
    }
    plan.point = ballAt(w, horizon);
    return plan;
}

std::optional<BodyCommand> interceptCommand(const WorldView& w, int horizon) {
    if (!w.ball.known) return std::nullopt;
    const InterceptPlan plan = selfIntercept(w, horizon);
    Vec2 target = plan.point;
    if (!plan.reachable) target = w.ball.pos;  // keep running after it
    // The ball comes to us: turn to face it instead of stepping on it.
    const Vec2 next_self = w.self.pos + w.self.vel;
    const Vec2 next_ball = w.ball.pos + w.ball.vel;
    if ((next_ball - next_self).norm() < w.kickableArea() - 0.2) {
        return turnToPoint(w, next_ball, 0.3);
    }
    GoToOptions opt;
    opt.dist_tolerance_m = std::max(0.2, w.kickableArea() - 0.35);
    opt.stop_at_target = plan.reachable && plan.cycles > 0;
    opt.stamina_reserve = 2600.0;  // just above effort_dec_thr (2400): effort never drops
    opt.angle_tolerance_rad = 0.3;
    auto cmd = goToPoint(w, target, opt);
    if (!cmd) {
        // At the interception point already: face the ball's arrival.
        return turnToPoint(w, next_ball, 0.3);
    }
    return cmd;
}

}  // namespace fuzzball::skills
