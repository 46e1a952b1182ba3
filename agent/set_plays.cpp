// See set_plays.hpp.
#include "agent/set_plays.hpp"

#include <algorithm>
#include <cmath>

#include "skills/ball_options.hpp"
#include "skills/body_ball.hpp"
#include "skills/body_kick.hpp"
#include "skills/body_model.hpp"
#include "skills/body_move.hpp"

namespace fuzzball::agent {

using core::Vec2;

Vec2 outsideCircle(const Vec2& p, const Vec2& centre, double radius) {
    const Vec2 rel = p - centre;
    const double d = rel.norm();
    if (d >= radius) return p;
    if (d < 1e-6) return centre + Vec2(-radius, 0.0);  // toward our goal
    return centre + rel * (radius / d);
}

std::optional<skills::BodyCommand> SetPlays::beforeKickOff(const skills::WorldView& w) {
    const Vec2 spot = config_.formation.slot(w.unum).kickoff;
    if (moved_mode_ != w.mode) {
        moved_mode_ = w.mode;
        moved_ = false;
    }
    if (!moved_ || (w.self.pos - spot).norm() > 1.0) {
        // A move is allowed any number of times here; once per entry plus corrections.
        if (!moved_ || (w.time % 10) == 0) {
            moved_ = true;
            return skills::moveCommand(spot);
        }
    }
    return skills::turnToPoint(w, Vec2(0.0, 0.0), 0.2);
}

bool SetPlays::isTaker(const skills::WorldView& w, const GameEvents& e) const {
    if (!w.ball.known) return false;
    const double mine = w.ballDist();
    const bool late = e.cycles_in_mode >= config_.set_plays.taker_timeout_cycles;
    for (const auto& t : w.teammates) {
        if (t.goalie || t.age_cycles > 20) continue;
        const double d = (t.pos - w.ball.pos).norm();
        if (late) {
            if (d + 5.0 < mine) return false;  // late: everyone roughly as near goes
            continue;
        }
        if (d < mine - 0.5) return false;
        if (std::abs(d - mine) <= 0.5 && t.unum > 0 && t.unum < w.unum) return false;
    }
    return true;
}

BallDecision SetPlays::setPlayKick(const skills::WorldView& w) const {
    BallDecision d;
    const Vec2 me = w.ball.pos;
    // The same pass judgement as in open play (receiver before every opponent), any direction.
    if (const auto pass = skills::bestPass(w, config_.baseline.options, false)) {
        d.activity = Activity::Pass;
        d.target = pass->target;
        d.candidate = pass->unum;
        d.end_speed = pass->end_speed;
        return d;
    }
    // Nobody open: a long kick forward, toward the middle.
    d.activity = Activity::Clear;
    Vec2 to = me + core::polar(30.0, core::angleOf(Vec2(40.0, 0.0) - me));
    to.x() = std::clamp(to.x(), -50.0, 50.0);
    to.y() = std::clamp(to.y(), -30.0, 30.0);
    d.target = to;
    return d;
}

std::optional<skills::BodyCommand> SetPlays::take(const skills::WorldView& w, const GameEvents& e,
                                                  const PositioningFlc&) {
    if (!w.ball.known) return std::nullopt;
    if (!w.ballKickable(0.05)) {
        skills::GoToOptions opt;
        opt.dist_tolerance_m = std::max(0.3, w.kickableArea() - 0.4);
        opt.stamina_reserve = 0.0;  // a set play must be taken, tired or not
        if (auto go = skills::goToPoint(w, w.ball.pos, opt)) return go;
        return skills::turnToPoint(w, w.ball.pos, 0.2);
    }
    const BallDecision k = setPlayKick(w);
    const bool late = e.cycles_in_mode >= config_.set_plays.taker_timeout_cycles;
    if (e.cycles_in_mode < config_.set_plays.taker_wait_cycles && !late) {
        if (auto turn = skills::turnToPoint(w, k.target, 0.3)) return turn;
        return std::nullopt;  // wait at the ball
    }
    std::optional<skills::KickPlan> plan =
        k.activity == Activity::Pass ? skills::pass(w, k.target, k.end_speed)
                                     : skills::planKick(w, k.target, w.params().ball_speed_max);
    if (!plan) plan = skills::planKick(w, k.target, 1.5);
    if (!plan) return std::nullopt;
    last_take_time_ = w.time;
    return plan->command;
}

std::optional<skills::BodyCommand> SetPlays::support(const skills::WorldView& w,
                                                     const PlaySituation& s,
                                                     const PositioningFlc& flc,
                                                     std::optional<double> offside_x) {
    PositionTarget t = positionTarget(config_.formation, flc, w, offside_x, s.ours);
    Vec2 p = t.point;
    if (s.kind == Situation::KickOff) p.x() = std::min(p.x(), -1.0);
    if (!s.ours && w.ball.known) {
        p = outsideCircle(p, w.ball.pos, config_.set_plays.clearance_m);
        if (s.kind == Situation::GoalKick && p.x() > 35.0 && std::abs(p.y()) < 21.5) p.x() = 35.0;
    }
    skills::GoToOptions opt;
    opt.dist_tolerance_m = 1.0;
    opt.stamina_reserve = config_.stamina.position_reserve;
    // Inside the clearance circle: get out now, whatever the stamina.
    if (!s.ours && w.ball.known && w.ballDist() < config_.set_plays.clearance_m) opt.stamina_reserve = 0.0;
    if (auto go = skills::goToPoint(w, p, opt)) return go;
    if (w.ball.known) return skills::turnToPoint(w, w.ball.pos, 0.3);
    return std::nullopt;
}

}  // namespace fuzzball::agent
