// See ball_roles.hpp.
#include "agent/ball_roles.hpp"

#include <algorithm>
#include <cmath>

#include "worldmodel/intercept.hpp"

namespace fuzzball::agent {

double positionValue(const core::Vec2& pos, std::optional<double> body_rad, const core::Vec2& ball) {
    const core::Vec2 rel = ball - pos;
    const double d = rel.norm();
    // Distance labels: near 1 at 0 m falling to 0 at 20 m; far the complement.
    const double near = std::clamp(1.0 - d / 20.0, 0.0, 1.0);
    const double far = 1.0 - near;
    // Orientation labels: facing 1 at 0 rad falling to 0 at pi; unknown: half and half.
    double facing = 0.5;
    if (body_rad) facing = 1.0 - std::abs(core::normalizeAngle(core::angleOf(rel) - *body_rad)) / core::kPi;
    const double away = 1.0 - facing;
    // Rules (Sugeno): near&facing -> 1, near&away -> 0.6, far&facing -> 0.3, far&away -> 0.
    const double v = (near * facing * 1.0 + near * away * 0.6 + far * facing * 0.3) /
                     std::max(1e-9, near * facing + near * away + far * facing + far * away);
    // Goal-side: closer to our goal than the ball is (can defend while attacking it).
    const core::Vec2 goal = skills::WorldView::ourGoal();
    const double goal_side = (pos - goal).norm() < (ball - goal).norm() ? 0.1 : 0.0;
    return std::clamp(v + goal_side, 0.0, 1.0);
}

ChaseJudgement judgeChase(const skills::WorldView& w, const RoleParams& p, bool chasing_now) {
    ChaseJudgement j;
    if (!w.ball.known) return j;
    // Self without turns, as the teammates' tables see us and as ours sees them: two players
    // never each rate the other better.
    const wm::InterceptTable& table = w.intercepts();
    j.self_cycles = table.self_cycles_unturned >= 0 ? table.self_cycles_unturned : 200;
    j.self_score = j.self_cycles -
                   p.position_value_weight_cycles *
                       positionValue(w.self.pos, w.self.body_rad, w.ball.pos);
    if (chasing_now) j.self_score -= p.keep_bonus_cycles;
    bool beaten = false;
    for (const wm::PlayerIntercept& row : table.teammates) {
        const wm::PlayerState& t = w.teammates[static_cast<size_t>(row.index)];
        if (t.goalie || t.age_cycles > p.max_teammate_age_cycles) continue;
        // Older estimates: the teammate may have moved toward the ball meanwhile; no bonus.
        const double cycles = row.cycles >= 0 ? row.cycles : 200;
        const double score =
            cycles - p.position_value_weight_cycles * positionValue(t.pos, t.body_rad, w.ball.pos);
        if (score < j.best_other_score) {
            j.best_other_score = score;
            j.best_other_unum = t.unum;
        }
        bool better = false;
        if (score < j.self_score - p.tie_margin_cycles) better = true;
        else if (std::abs(score - j.self_score) <= p.tie_margin_cycles && t.unum > 0 &&
                 t.unum < w.unum && !chasing_now)
            better = true;
        beaten = beaten || better;
    }
    j.chase = !beaten;
    return j;
}

DribbleBlock judgeDribbleBlock(const skills::WorldView& w, const RoleParams& p, int chaser_unum) {
    DribbleBlock b;
    const core::Vec2 to_goal = skills::WorldView::ourGoal() - w.ball.pos;
    const double dist = to_goal.norm();
    const double speed = p.second_presser_run_speed;
    if (!w.ball.known || speed <= 0.0 || dist < 1e-6) return b;
    const core::Vec2 run = to_goal * (speed / dist);
    const int horizon = static_cast<int>(std::ceil(dist / speed));
    auto meet = [&](const core::Vec2& pos, const core::Vec2& vel, const core::PlayerType& type) {
        wm::InterceptQuery q;
        q.pos = pos;
        q.vel = vel;
        q.effort = type.effort_max;
        q.control_radius = p.second_presser_reach_m;
        return wm::interceptPath(q, type, w.params(), w.ball.pos, run, horizon);
    };
    const wm::InterceptResult self = meet(w.self.pos, w.self.vel, w.type());
    if (self.cycles < 0) return b;
    for (const wm::PlayerState& t : w.teammates) {
        if (t.goalie || t.unum == chaser_unum || t.age_cycles > p.max_teammate_age_cycles) continue;
        const wm::InterceptResult r =
            meet(t.pos, t.vel_known ? t.vel : core::Vec2::Zero(), w.typeOf(t.type_id));
        if (r.cycles < 0) continue;
        if (r.cycles < self.cycles || (r.cycles == self.cycles && t.unum > 0 && t.unum < w.unum))
            return b;
    }
    b.self_blocks = true;
    b.point = self.point;
    return b;
}

}  // namespace fuzzball::agent
