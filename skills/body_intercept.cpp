// See body_intercept.hpp.
#include "skills/body_intercept.hpp"

#include <algorithm>

#include "skills/body_model.hpp"
#include "skills/body_move.hpp"

namespace fuzzball::skills {

InterceptPlan selfIntercept(const WorldView& w) {
    InterceptPlan plan;
    if (!w.ball.known) return plan;
    const wm::InterceptTable& t = w.intercepts();
    if (t.self_cycles >= 0) {
        plan.cycles = t.self_cycles;
        plan.point = t.self_point;
        plan.reachable = true;
    } else {
        plan.point = ballPositionAfter(w.ball.pos, w.ball.vel, w.params().ball_decay, 60);
    }
    return plan;
}

std::optional<BodyCommand> interceptCommand(const WorldView& w, double stamina_reserve) {
    if (!w.ball.known) return std::nullopt;
    const InterceptPlan plan = selfIntercept(w);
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
    opt.stamina_reserve = stamina_reserve;
    // Turn beyond the 12 degrees the table's model allows; within them steer with the dash
    // direction: the run stays on the line the table predicted.
    opt.angle_tolerance_rad = core::deg2rad(12.0);
    opt.steer_dash = true;
    auto cmd = goToPoint(w, target, opt);
    if (!cmd) {
        // At the interception point already: face the ball's arrival.
        return turnToPoint(w, next_ball, 0.3);
    }
    return cmd;
}

}  // namespace fuzzball::skills
