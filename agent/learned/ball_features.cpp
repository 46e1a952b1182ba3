// See ball_features.hpp.
#include "agent/learned/ball_features.hpp"

#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "skills/body_ball.hpp"
#include "skills/body_model.hpp"

namespace fuzzball::agent::learned {

using core::Vec2;

double dribbleDirection(int i) { return core::deg2rad(-90.0 + 45.0 * i); }

double shootPointY(int i, double spacing_m) {
    const int step = (i + 1) / 2;
    return (i % 2 == 1 ? 1.0 : -1.0) * step * spacing_m;
}

int coneCount(const skills::WorldView& w, const Vec2& from, const Vec2& to, double cone_rad,
              double beyond_m) {
    const Vec2 axis = to - from;
    const double len = axis.norm();
    if (len < 1e-6) return 0;
    const double axis_dir = core::angleOf(axis);
    const double half = cone_rad / 2.0;
    int n = 0;
    for (const auto& o : w.opponents) {
        const Vec2 rel = o.pos - from;
        const double d = rel.norm();
        if (d < 1e-6 || d > len + beyond_m) continue;
        if (std::abs(core::normalizeAngle(core::angleOf(rel) - axis_dir)) <= half) ++n;
    }
    return n;
}

bool clearLine(const skills::WorldView& w, const Vec2& from, const Vec2& to, double clearance_m) {
    const Vec2 axis = to - from;
    const double len = axis.norm();
    if (len < 1e-6) return true;
    const Vec2 u = axis / len;
    for (const auto& o : w.opponents) {
        const Vec2 rel = o.pos - from;
        const double along = std::clamp(rel.dot(u), 0.0, len);
        if ((rel - along * u).norm() < clearance_m) return false;
    }
    return true;
}

// The intercept table of the kick each candidate would make: the receiver (pass), the goal
// line (shot) or the dribbler (dribble) must be first by the configured margin, so the learner
// chooses among options that can work, as the if-else decision does.
// Judged where the shot crosses the goal line (0.5 m inside the goal, as the if-else shot):
// the points are on the back of the goal, which nobody has to reach.
bool shotIsSafe(const skills::WorldView& w, const Vec2& point, const ShootConfig& c) {
    if (c.safe_margin_cycles <= kNoMarginCheck) return true;
    const Vec2 ball = w.ball.pos;
    const double line_x = core::field::kHalfLength + 0.5;
    const double t = point.x() > line_x && ball.x() < line_x ? (line_x - ball.x()) / (point.x() - ball.x()) : 1.0;
    const Vec2 crossing = ball + t * (point - ball);
    const skills::PassReach r = skills::passReach(w, ball, crossing, w.params().ball_speed_max, -1);
    return r.ball_cycles < wm::InterceptTable::kNever &&
           r.opponent_cycles - r.ball_cycles >= c.safe_margin_cycles;
}

// The dribbler meets the ball where the dribble kick stops pushing it, so the opponents must
// need longer than the ball takes to roll there. (The table's own self entry is 0: the ball
// is kickable now.)
bool dribbleIsSafe(const skills::WorldView& w, double dir, const DribbleConfig& c) {
    if (c.safe_margin_cycles <= kNoMarginCheck) return true;
    const double kick_m = skills::DribbleOptions{}.kick_dist_m;
    const double decay = w.params().ball_decay;
    double v = skills::firstSpeedFor(kick_m, 0.6, decay);
    const wm::InterceptTable t = w.interceptsFor(w.ball.pos, core::polar(v, dir), false);
    int roll_cycles = 0;
    for (double travelled = 0.0; travelled < kick_m - 1e-6 && roll_cycles < 50; ++roll_cycles) {
        travelled += v;
        v *= decay;
    }
    return t.opponentCycles() - roll_cycles >= c.safe_margin_cycles;
}

// The team's pass evaluator with this activity's distances, age cut-off and safety margin:
// each receiver's candidate is the better of the pass to him and the through pass ahead of
// him, and none beyond the offside line.
skills::OptionParams passParams(const PassConfig& c, const skills::OptionParams& team) {
    skills::OptionParams o = team;
    o.pass_min_m = c.min_distance_m;
    o.pass_max_m = c.max_distance_m;
    o.max_teammate_age = c.max_teammate_age_cycles;
    o.pass_safety_cycles = c.safe_margin_cycles;
    o.through_passes = c.through_passes;
    return o;
}

Candidate passCandidate(const skills::WorldView& w, const PassConfig& c, int unum, const Vec2& target,
                        double end_speed) {
    const Vec2 ball = w.ball.pos;
    Candidate k;
    k.id = unum;
    k.action = static_cast<std::size_t>(unum - 2);
    k.target = target;
    k.end_speed = end_speed;
    k.dir_rad = core::angleOf(target - ball);
    k.crisp = {static_cast<double>(coneCount(w, ball, target, core::deg2rad(c.cone_deg), c.cone_beyond_m)),
               (target - ball).norm(), target.x() - w.self.pos.x()};
    return k;
}

Candidate dribbleCandidate(const skills::WorldView& w, const DribbleConfig& c, double dir, int index) {
    const Vec2 me = w.self.pos;
    const double to_goal = core::angleOf(skills::WorldView::theirGoal() - me);
    Candidate k;
    k.id = index;
    k.action = static_cast<std::size_t>(index);
    k.target = me + core::polar(c.look_ahead_m, dir);
    k.dir_rad = dir;
    k.crisp = {static_cast<double>(coneCount(w, me, k.target, core::deg2rad(c.cone_deg), 0.0)),
               std::abs(core::rad2deg(core::normalizeAngle(dir - to_goal))), 0.0, 0.0};
    // The optional variables follow in order; the state space reads as many as it has.
    std::size_t next = 2;
    if (c.field_position) k.crisp[next++] = w.ball.pos.x();
    if (c.pressure) {
        // No opponent known: as free as the variable's far label.
        const wm::PlayerState* o = w.nearestOpponent(w.ball.pos);
        k.crisp[next] = o ? (o->pos - w.ball.pos).norm() : c.pressure_m.max;
    }
    return k;
}

Candidate shotCandidate(const skills::WorldView& w, const ShootConfig& c, const Vec2& point, int index) {
    // An unseen goalie is assumed in the middle of his goal, where he usually is.
    const wm::PlayerState* g = w.opponentGoalie();
    const double goalie_y = g ? g->pos.y() : 0.0;
    const Vec2 ball = w.ball.pos;
    Candidate k;
    k.id = static_cast<int>(std::lround(point.y()));
    k.action = static_cast<std::size_t>(index);
    k.target = point;
    k.dir_rad = core::angleOf(point - ball);
    k.crisp = {static_cast<double>(coneCount(w, ball, point, core::deg2rad(c.cone_deg), 0.0)),
               std::abs(point.y() - goalie_y), (point - ball).norm()};
    return k;
}

int nearestDribbleIndex(double dir) {
    const int i = static_cast<int>(std::lround((core::rad2deg(core::normalizeAngle(dir)) + 90.0) / 45.0));
    return ((i % kDribbleDirections) + kDribbleDirections) % kDribbleDirections;
}

int nearestShootIndex(double y, double spacing_m) {
    const int step = std::min(static_cast<int>(std::lround(std::abs(y) / spacing_m)), (kShootPoints - 1) / 2);
    if (step == 0) return 0;
    return y > 0.0 ? 2 * step - 1 : 2 * step;
}

void passCandidates(const skills::WorldView& w, const PassConfig& c, const skills::OptionParams& team,
                    std::vector<Candidate>& out) {
    out.clear();
    const skills::OptionParams o = passParams(c, team);
    for (std::size_t ti = 0; ti < w.teammates.size(); ++ti) {
        const wm::PlayerState& t = w.teammates[ti];
        // The goalie starts first (scripts/start.sh), so unum 1 is ours even when the see
        // did not carry the goalie marker.
        if (t.unum <= 1 || t.unum > 1 + kPassActions) continue;
        const auto pass = skills::bestPassTo(w, o, ti);
        if (!pass || !clearLine(w, w.ball.pos, pass->target, c.clear_line_m)) continue;
        out.push_back(passCandidate(w, c, t.unum, pass->target, pass->end_speed));
    }
}

void dribbleCandidates(const skills::WorldView& w, const DribbleConfig& c,
                       std::vector<Candidate>& out) {
    out.clear();
    const Vec2 me = w.self.pos;
    const double hx = core::field::kHalfLength, hy = core::field::kHalfWidth;
    for (int i = 0; i < kDribbleDirections; ++i) {
        const double dir = dribbleDirection(i);
        if (c.off_pitch_check_m > 0.0) {
            const Vec2 p = me + core::polar(c.off_pitch_check_m, dir);
            if (std::abs(p.x()) > hx || std::abs(p.y()) > hy) continue;
        }
        const Candidate k = dribbleCandidate(w, c, dir, i);
        if (k.crisp[1] > c.max_goal_angle_deg + 1e-9) continue;
        out.push_back(k);
    }
    // Only the directions the dribbler keeps; when none is, all or none stay candidates.
    const auto unsafe = [&](const Candidate& k) { return !dribbleIsSafe(w, k.dir_rad, c); };
    const auto kept = std::count_if(out.begin(), out.end(), [&](const Candidate& k) { return !unsafe(k); });
    if (kept > 0 || !c.unsafe_when_none_safe) out.erase(std::remove_if(out.begin(), out.end(), unsafe), out.end());
}

void shootCandidates(const skills::WorldView& w, const ShootConfig& c, std::vector<Candidate>& out) {
    out.clear();
    const Vec2 ball = w.ball.pos;
    if ((Vec2(c.goal_x_m, 0.0) - ball).norm() > c.max_distance_m) return;
    for (int i = 0; i < kShootPoints; ++i) {
        const Vec2 point(c.goal_x_m, shootPointY(i, c.point_spacing_m));
        if (shotIsSafe(w, point, c)) out.push_back(shotCandidate(w, c, point, i));
    }
}

}  // namespace fuzzball::agent::learned
