// See ball_options.hpp.
#include "skills/ball_options.hpp"

#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "skills/body_ball.hpp"
#include "skills/body_kick.hpp"
#include "skills/body_model.hpp"

namespace fuzzball::skills {

namespace {

bool onPitch(const Vec2& p, double margin) {
    return std::abs(p.x()) < core::field::kHalfLength - margin &&
           std::abs(p.y()) < core::field::kHalfWidth - margin;
}

// Ground a pass gains: forward progress, more near their goal, less for a tight margin.
double passValue(const WorldView& w, const PassOption& o) {
    const double gain = o.target.x() - w.ball.pos.x();
    const double goal_near = std::max(0.0, 30.0 - (WorldView::theirGoal() - o.target).norm());
    return gain + 0.5 * goal_near + std::min(o.margin_cycles, 6) * 0.5;
}

// A pass the receiver misses rolls on: one that would then cross our goal line between the
// posts (with a 1 m margin) before it stops is never played, however safe its receiver.
bool missedPassScores(const WorldView& w, const Vec2& target, double first_speed) {
    const Vec2 from = w.ball.pos;
    const Vec2 u = (target - from) / std::max((target - from).norm(), 1e-9);
    if (u.x() > -1e-6) return false;
    const double to_line = (-core::field::kHalfLength - from.x()) / u.x();
    const double rolls = first_speed / (1.0 - w.params().ball_decay);
    return to_line <= rolls && std::abs(from.y() + to_line * u.y()) < w.params().goal_width / 2.0 + 1.0;
}

PassOption passOption(const WorldView& w, size_t index, const Vec2& target, double first_speed,
                      double end_speed, const PassReach& r, int delay, bool through) {
    PassOption o;
    o.target = target;
    o.unum = w.teammates[index].unum;
    o.first_speed = first_speed;
    o.end_speed = end_speed;
    o.margin_cycles = r.opponent_cycles - r.receiver_cycles - delay;
    o.through = through;
    o.value = passValue(w, o);
    return o;
}

std::optional<PassOption> judgePass(const WorldView& w, const OptionParams& p, size_t index,
                                    const Vec2& target, double end_speed, bool through) {
    const double dist = (target - w.ball.pos).norm();
    if (dist < p.pass_min_m || dist > p.pass_max_m || !onPitch(target, 1.5)) return std::nullopt;
    const double decay = w.params().ball_decay;
    const double v0 = std::min(w.params().ball_speed_max, firstSpeedFor(dist, end_speed, decay));
    // A pass that needs more than one kick leaves kick_steps - 1 cycles later, and the
    // opponents close in meanwhile: the pass one kick can send now, slower but still arriving
    // at min_end_speed or faster, is judged first.
    const int receiver = static_cast<int>(index);
    const int safety = p.pass_safety_cycles + (through ? p.through_extra_safety_cycles : 0);
    const double one_kick = oneKickMaxSpeed(w, target);
    if (one_kick + 1e-6 < v0) {
        const double slow_end = one_kick - dist * (1.0 - decay);
        if (slow_end >= p.min_end_speed && !missedPassScores(w, target, one_kick)) {
            const PassReach slow = passReach(w, w.ball.pos, target, one_kick, receiver);
            if (slow.receiver_cycles + safety <= slow.opponent_cycles)
                return passOption(w, index, target, one_kick, slow_end, slow, 0, through);
        }
    }
    const int delay = one_kick + 1e-6 < v0 ? p.multi_kick_delay_cycles : 0;
    if (missedPassScores(w, target, v0)) return std::nullopt;
    const PassReach r = passReach(w, w.ball.pos, target, v0, receiver);
    if (r.receiver_cycles + safety + delay > r.opponent_cycles) return std::nullopt;
    return passOption(w, index, target, v0, end_speed, r, delay, through);
}

}  // namespace

std::optional<PassOption> bestPassTo(const WorldView& w, const OptionParams& p, size_t index) {
    const wm::PlayerState& t = w.teammates[index];
    if (t.goalie || t.unum == 1 || t.age_cycles > p.max_teammate_age) return std::nullopt;
    if (t.pos.x() > w.offside_x.value_or(core::field::kHalfLength)) return std::nullopt;
    std::optional<PassOption> best;
    const Vec2 ahead = t.pos + Vec2(p.through_lead_m, 0.0);
    for (const auto& o : {judgePass(w, p, index, t.pos, p.pass_end_speed, false),
                          p.through_passes ? judgePass(w, p, index, ahead, p.through_end_speed, true)
                                           : std::nullopt}) {
        if (o && (!best || o->value > best->value)) best = o;
    }
    return best;
}

std::optional<PassOption> bestPass(const WorldView& w, const OptionParams& p, bool forward_only) {
    std::optional<PassOption> best;
    for (size_t i = 0; i < w.teammates.size(); ++i) {
        if (forward_only && w.teammates[i].pos.x() < w.ball.pos.x() - p.pass_back_m) continue;
        const auto o = bestPassTo(w, p, i);
        if (o && (!best || o->value > best->value)) best = o;
    }
    return best;
}

std::optional<ShotOption> bestShot(const WorldView& w, const OptionParams& p) {
    std::optional<ShotOption> best;
    const double half = w.params().goal_width / 2.0 - 0.7;  // inside the posts
    for (int i = -6; i <= 6; ++i) {
        const Vec2 point(core::field::kHalfLength + 0.5, half * i / 6.0);
        const PassReach r = passReach(w, w.ball.pos, point, w.params().ball_speed_max, -1);
        const int margin = r.opponent_cycles - r.ball_cycles;
        if (r.ball_cycles >= wm::InterceptTable::kNever || margin < p.shot_safety_cycles) continue;
        // Ties: the point farther from the goalie's side wins by being nearer a post.
        if (!best || margin > best->margin_cycles ||
            (margin == best->margin_cycles && std::abs(point.y()) > std::abs(best->point.y())))
            best = ShotOption{point, margin};
    }
    return best;
}

std::optional<DribbleOption> bestDribble(const WorldView& w, const OptionParams& p) {
    std::optional<DribbleOption> best;
    const double to_goal = core::angleOf(WorldView::theirGoal() - w.ball.pos);
    double best_value = -1e9;
    for (int k = -4; k <= 4; ++k) {
        const double dir = core::normalizeAngle(to_goal + k * core::kPi / 8.0);
        const Vec2 next = w.ball.pos + core::polar(p.dribble_kick_m, dir);
        if (!onPitch(next, 2.0)) continue;
        const double v0 = firstSpeedFor(p.dribble_kick_m, 0.6, w.params().ball_decay);
        const wm::InterceptTable t = w.interceptsFor(w.ball.pos, core::polar(v0, dir), true);
        const int margin = t.opponentCycles() - t.selfCycles();
        if (margin < p.dribble_safety_cycles) continue;
        const double value = std::min(margin, 8) - 1.5 * std::abs(k);
        if (value > best_value) {
            best_value = value;
            best = DribbleOption{dir, margin};
        }
    }
    return best;
}

}  // namespace fuzzball::skills
