// See goalie_brain.hpp.
#include "goalie/goalie_brain.hpp"

#include <algorithm>
#include <cmath>

#include "agent/set_plays.hpp"
#include "skills/ball_options.hpp"
#include "skills/body_ball.hpp"
#include "skills/body_intercept.hpp"
#include "skills/body_kick.hpp"
#include "skills/body_model.hpp"
#include "skills/body_move.hpp"
#include "skills/neck_view.hpp"

namespace fuzzball::goalie {

using agent::Situation;
using core::Vec2;
namespace field = core::field;

std::optional<double> GoalieGeometry::goalLineCrossingY(const Vec2& pos, const Vec2& vel,
                                                        double decay) {
    if (vel.x() >= -1e-3) return std::nullopt;
    const double dist_x = pos.x() + field::kHalfLength;  // to our goal line
    if (dist_x < 0) return std::nullopt;
    // The ball covers at most |vx| / (1 - decay) along x.
    if (-vel.x() / (1.0 - decay) < dist_x) return std::nullopt;
    return pos.y() + vel.y() * (dist_x / -vel.x());
}

GoalieBrain::GoalieBrain(const AgentSetup& setup, const core::msg::InitReply& init)
    : agent::AgentBase(setup, init) {}

Vec2 GoalieBrain::guardPoint(const Vec2& ball, const agent::GoalieParams& g, double goal_width_m) {
    // The bisector of the angle the posts make at the ball meets the goal line where the
    // distances to the posts divide it (angle bisector theorem): the goalie stands on it.
    const double half = goal_width_m / 2.0;
    const Vec2 post_a(-field::kHalfLength, -half), post_b(-field::kHalfLength, half);
    const double da = (ball - post_a).norm(), db = (ball - post_b).norm();
    const Vec2 foot(-field::kHalfLength, -half + 2.0 * half * da / std::max(1e-6, da + db));
    const Vec2 to_ball = ball - foot;
    const double d = to_ball.norm();
    // Further out the farther the ball is (time to come back); near the line for a ball
    // close in, where a shot comes too fast to be reached from further out.
    const double r = std::clamp(g.line_depth_m + g.guard_advance_share * std::min(d, 40.0),
                                g.line_depth_m, std::max(g.line_depth_m, g.guard_max_depth_m));
    Vec2 p = d < 1e-6 ? Vec2(foot.x() + g.line_depth_m, foot.y()) : Vec2(foot + to_ball * (std::min(r, d) / d));
    p.x() = std::clamp(p.x(), -field::kHalfLength + 0.5, -field::kHalfLength + g.guard_max_depth_m);
    p.y() = std::clamp(p.y(), -(field::kGoalAreaHalfWidth - 2.5), field::kGoalAreaHalfWidth - 2.5);
    return p;
}

double GoalieBrain::catchReach() const {
    // catchable_area_l: sure inside l (2 - stretch), likely up to l stretch; l is the middle.
    return view().params().catchable_area_l;
}

void GoalieBrain::act(agent::ActionEffector& out) {
    const skills::WorldView& w = view();
    const agent::PlaySituation s = situation();
    if (w.mode != last_mode_) {
        moves_done_ = 0;
        last_mode_ = w.mode;
    }
    // Back-pass rule: a ball a teammate played last must not be caught.
    if (events().owner == agent::BallOwner::Teammate) teammate_touched_last_ = true;
    if (events().owner == agent::BallOwner::Opponent) teammate_touched_last_ = false;
    // Right after our own kick (a kick out) no catch: catching it again would hold the ball
    // for ever (and is a second touch after a free kick); the goalie clears it instead.
    self_kicked_last_ = events().last_kick_time >= 0 &&
                        w.time - events().last_kick_time <= config().goalie.no_recatch_cycles &&
                        events().owner_since <= events().last_kick_time;

    std::optional<skills::BodyCommand> body;
    switch (s.kind) {
        case Situation::BeforeKickOff:
            setActivity("kickoff_position");
            if ((w.self.pos - Vec2(-50.0, 0.0)).norm() > 1.0) body = skills::moveCommand(Vec2(-50.0, 0.0));
            else body = skills::turnToPoint(w, Vec2(0.0, 0.0), 0.2);
            break;
        case Situation::PlayOn:
            body = playOn();
            break;
        case Situation::GoalKick:
            if (s.ours) {
                setActivity("goal_kick");
                body = kickOut(false);
            } else {
                setActivity("guard");
                body = guard();
            }
            break;
        case Situation::FreeKick:
            if (s.ours && w.ball.known && field::inOurPenaltyArea(w.ball.pos) &&
                w.ballKickable()) {
                setActivity("kick_out");
                body = kickOut(true);
                break;
            }
            [[fallthrough]];
        default:
            setActivity("guard");
            body = guard();
            break;
    }
    if (body) out.setBody(*body);
    lookAtBall(out, body);
}

void GoalieBrain::lookAtBall(agent::ActionEffector& out, const std::optional<skills::BodyCommand>& body) {
    const skills::WorldView& w = view();
    const double body_after = skills::bodyAfter(w, body);
    // The ball near our goal: the narrow view (a see every cycle in synch mode) on the ball,
    // so a shot's path is measured early; elsewhere the normal view sweeps the field.
    const bool near = w.ball.known && w.ball.pos_age_cycles <= 3 &&
                      (w.ball.pos - Vec2(-field::kHalfLength, 0.0)).norm() < config().goalie.watch_ball_within_m;
    const auto want = near ? core::cmd::ViewWidth::Narrow : core::cmd::ViewWidth::Normal;
    if (auto v = skills::changeViewTo(want, worldModel().viewWidth())) out.setView(*v);
    if (near) out.setNeck(skills::neckToPoint(w, body_after, w.ball.pos + w.ball.vel));
    else out.setNeck(skills::neckScan(w, body_after, 1));
}

std::optional<skills::BodyCommand> GoalieBrain::tryCatch() {
    const skills::WorldView& w = view();
    if (!w.ball.known || w.catch_ban_cycles > 0 || teammate_touched_last_ || self_kicked_last_)
        return std::nullopt;
    if (!field::inOurPenaltyArea(w.ball.pos, 0.3)) return std::nullopt;
    const Vec2 rel = w.ball.pos - w.self.pos;
    const double d = rel.norm();
    const auto& sp = w.params();
    const double l_max = sp.catchable_area_l * w.type().catchable_area_l_stretch;
    if (d > l_max - 0.15) return std::nullopt;  // a catch that misses bans the next ones
    const double dir = core::normalizeAngle(core::angleOf(rel) - w.self.body_rad);
    if (std::abs(dir) > core::deg2rad(sp.max_catch_angle)) return std::nullopt;
    return skills::catchCommand(dir);
}

std::optional<skills::BodyCommand> GoalieBrain::playOn() {
    const skills::WorldView& w = view();
    if (!w.ball.known || w.ball.pos_age_cycles > 20) {
        setActivity("search");
        return skills::turnCommand(core::deg2rad(60.0));
    }
    if (auto c = tryCatch()) {
        setActivity("catch");
        return c;
    }
    // A kickable ball we may not (or cannot) catch: clear it.
    if (w.ballKickable()) {
        setActivity("clear");
        if (auto p = skills::clearBall(w)) return p->command;
    }
    const auto& sp = w.params();
    const double decay = sp.ball_decay;
    // A shot: the ball's path crosses our goal line between the posts (with a margin).
    const auto cross_y = GoalieGeometry::goalLineCrossingY(w.ball.pos, w.ball.vel, decay);
    const bool shot = cross_y && std::abs(*cross_y) < field::kGoalAreaHalfWidth - 1.0;
    const double reach = std::min(catchReach(), w.kickableArea() + 0.2) - 0.15;
    if (shot) {
        // The earliest point of the path we reach before the ball passes the goal line.
        for (int c = 0; c <= 40; ++c) {
            const Vec2 b = skills::ballPositionAfter(w.ball.pos, w.ball.vel, decay, c);
            if (b.x() < -field::kHalfLength) break;
            const auto r = skills::cyclesToReach(w.type(), sp, w.self.pos, w.self.vel,
                                                 w.self.body_rad, w.self.effort, b, reach, c);
            if (r.cycles <= c) {
                setActivity("save");
                skills::GoToOptions opt;
                opt.dist_tolerance_m = 0.3;
                opt.stamina_reserve = 0.0;
                opt.stop_at_target = c > 1;
                opt.angle_tolerance_rad = 0.2;
                if (auto go = skills::goToPoint(w, b, opt)) return go;
                return skills::turnToPoint(w, b + w.ball.vel, 0.3);
            }
        }
        // Not reachable in time on the path: step toward the crossing point on the line.
        setActivity("save");
        const Vec2 line_pt(-field::kHalfLength + 0.5, std::clamp(*cross_y, -7.0, 7.0));
        skills::GoToOptions opt;
        opt.dist_tolerance_m = 0.2;
        opt.stamina_reserve = 0.0;
        opt.stop_at_target = false;
        opt.angle_tolerance_rad = 0.6;  // a side dash beats a turn when time is short
        if (auto go = skills::goToPoint(w, line_pt, opt)) return go;
    }
    // A loose ball near our goal that we reach clearly before their players, and before ours
    // (a teammate who gets there first plays it, and the goal is not left empty for it).
    const skills::InterceptPlan mine = skills::selfIntercept(w);
    const int opp_best = w.intercepts().opponentCycles();
    if (rushes(mine)) {
        setActivity("rush");
        return skills::interceptCommand(w, 0.0);
    }
    if (mine.reachable && field::inOurPenaltyArea(mine.point, 0.5) &&
        (mine.point - Vec2(-field::kHalfLength, 0.0)).norm() <= config().goalie.max_advance_m + 4.0 &&
        mine.cycles + config().goalie.leave_goal_margin_cycles < opp_best &&
        mine.cycles <= w.intercepts().teammateCycles()) {
        setActivity("leave_goal");
        return skills::interceptCommand(w, config().stamina.chase_reserve);
    }
    return guard();
}

// An opponent has the ball near our goal (at his feet: he plays it next cycle) and nobody of
// ours gets there before the goalie: it runs at the ball, narrowing the shot and catching
// the ball the moment a dribble kick brings it within reach.
bool GoalieBrain::rushes(const skills::InterceptPlan& mine) const {
    const skills::WorldView& w = view();
    const double within = config().goalie.rush_within_m;
    if (within <= 0.0 || !mine.reachable || w.intercepts().opponentCycles() > 1) return false;
    if ((w.ball.pos - Vec2(-field::kHalfLength, 0.0)).norm() > within) return false;
    return field::inOurPenaltyArea(w.ball.pos, 0.0) && mine.cycles <= w.intercepts().teammateCycles();
}

std::optional<skills::BodyCommand> GoalieBrain::guard() {
    const skills::WorldView& w = view();
    if (!w.ball.known) return skills::turnCommand(core::deg2rad(60.0));
    // Aim at where the ball will be shortly, so the goalie is ready when it arrives.
    const Vec2 ball_soon = skills::ballPositionAfter(w.ball.pos, w.ball.vel, w.params().ball_decay, 3);
    const Vec2 p = guardPoint(ball_soon, config().goalie, w.params().goal_width);
    skills::GoToOptions opt;
    opt.dist_tolerance_m = 0.4;
    opt.stamina_reserve = config().stamina.goalie_guard_reserve;
    opt.angle_tolerance_rad = 0.35;
    // A short move keeps the ball in front (back and side dashes): a goalie who turns to run
    // back to its spot cannot see the shot that comes meanwhile.
    const agent::GoalieParams& g = config().goalie;
    const double off_ball = std::abs(core::normalizeAngle(core::angleOf(p - w.self.pos) -
                                                          core::angleOf(w.ball.pos - w.self.pos)));
    if ((p - w.self.pos).norm() < g.face_ball_within_m && off_ball > core::deg2rad(g.face_ball_tolerance_deg)) {
        if (auto go = skills::goToPointFacing(w, p, w.ball.pos, core::deg2rad(g.face_ball_tolerance_deg), opt))
            return go;
    } else if (auto go = skills::goToPoint(w, p, opt)) {
        return go;
    }
    return skills::turnToPoint(w, w.ball.pos, 0.25);
}

std::optional<skills::BodyCommand> GoalieBrain::kickOut(bool after_catch) {
    const skills::WorldView& w = view();
    if (!w.ball.known) return std::nullopt;
    if (!w.ballKickable(0.05)) {
        skills::GoToOptions opt;
        opt.dist_tolerance_m = std::max(0.3, w.kickableArea() - 0.4);
        opt.stamina_reserve = 0.0;
        return skills::goToPoint(w, w.ball.pos, opt);
    }
    const int waited = events().cycles_in_mode;
    const int wait = config().goalie.kick_out_wait_cycles;
    if (after_catch && moves_done_ == 0 && waited >= 2) {
        // Move to the side of the penalty area with fewer opponents (one of the two moves).
        int up = 0, down = 0;
        for (const auto& o : w.opponents) (o.pos.y() < 0 ? up : down)++;
        moves_done_ = 1;
        return skills::moveCommand(Vec2(-field::kHalfLength + 12.0, up <= down ? -10.0 : 10.0));
    }
    if (waited < wait && waited < 80) return skills::turnToPoint(w, Vec2(0.0, w.self.pos.y()), 0.3);
    // The open-play pass judgement (receiver before every opponent), to a teammate out of
    // the area; else a clearance.
    const auto pass = skills::bestPass(w, config().baseline.options, false);
    if (pass && pass->target.x() > -36.0 && (pass->target - w.ball.pos).norm() >= 12.0) {
        if (auto p = skills::pass(w, pass->target, pass->end_speed)) return p->command;
    }
    if (auto p = skills::clearBall(w)) return p->command;
    return skills::planKick(w, Vec2(0.0, w.ball.pos.y() < 0 ? -25.0 : 25.0), w.params().ball_speed_max)
        .value_or(skills::KickPlan{skills::kickCommand(100.0, 0.0)})
        .command;
}

}  // namespace fuzzball::goalie
