// See outcome.hpp.
#include "agent/learned/outcome.hpp"

#include <algorithm>

#include "agent/play_situation.hpp"
#include "core/field.hpp"

namespace fuzzball::agent::learned {

std::string_view outcomeName(Outcome o) {
    switch (o) {
        case Outcome::Self: return "self";
        case Outcome::Teammate: return "teammate";
        case Outcome::Opponent: return "opponent";
        case Outcome::GoalFor: return "goal_for";
        case Outcome::GoalAgainst: return "goal_against";
        case Outcome::SetPlayOurs: return "setplay_ours";
        case Outcome::SetPlayTheirs: return "setplay_theirs";
        case Outcome::Timeout: return "timeout";
        case Outcome::Unresolved: return "unresolved";
    }
    return "?";
}

double passReward(double gain_m, const RewardConfig& r) {
    const double f = std::min(std::abs(gain_m) / r.pass_full_gain_m, 1.0);
    if (gain_m >= 0.0) return r.pass_backward_start + (r.pass_forward_max - r.pass_backward_start) * f;
    return r.pass_backward_start + (r.pass_backward_min - r.pass_backward_start) * f;
}

namespace {

bool isLoss(Outcome o) { return o == Outcome::Opponent || o == Outcome::GoalAgainst || o == Outcome::SetPlayTheirs; }

double activityReward(const PossessionFacts& f, Outcome o, double receive_x, const RewardConfig& r) {
    const bool lost = isLoss(o);
    switch (f.activity) {
        case Activity::Pass:
            if (lost) return r.pass_intercepted;
            if (o == Outcome::Teammate || o == Outcome::GoalFor) return passReward(receive_x - f.kick_x, r);
            return 0.0;
        case Activity::Dribble:
            if (lost) return r.dribble_lost;
            if (o == Outcome::SetPlayOurs) return 0.0;
            return r.dribble_max * f.goal_cos;
        case Activity::Shoot:
            if (lost) return r.shoot_lost;
            if (o == Outcome::GoalFor) return r.shoot_goal;
            return 0.0;
        default:
            return 0.0;
    }
}

// Where the ball went, on top of the thesis's activity rewards: ground gained while the ball
// stays ours, and a loss that costs more the nearer it is to our goal (0 at the half-way
// line, lost_depth_extra at our goal line).
double territoryReward(const PossessionFacts& f, Outcome o, double receive_x, const RewardConfig& r) {
    if (isLoss(o)) {
        const double depth = std::clamp(-receive_x / core::field::kHalfLength, 0.0, 1.0);
        return r.lost_depth_extra * depth;
    }
    return r.progress_per_m * (receive_x - f.kick_x);
}

}  // namespace

std::optional<double> rewardFor(const PossessionFacts& f, Outcome o, double receive_x,
                                const RewardConfig& r) {
    if (o == Outcome::Unresolved) return std::nullopt;
    if (o == Outcome::Timeout) return r.timeout;
    return activityReward(f, o, receive_x, r) + territoryReward(f, o, receive_x, r);
}

std::optional<Outcome> detectOutcome(const PendingMark& mark, const GameEvents& e,
                                     core::msg::Side our_side, int timeout_cycles) {
    if (e.time <= mark.kick_time) return std::nullopt;
    if (e.our_score > mark.our_score) return Outcome::GoalFor;
    if (e.their_score > mark.their_score) return Outcome::GoalAgainst;
    if (e.mode == core::PlayMode::AfterGoal_L || e.mode == core::PlayMode::AfterGoal_R) {
        // The referee's mode may come before the score update.
        const bool left = e.mode == core::PlayMode::AfterGoal_L;
        return left == (our_side == core::msg::Side::Left) ? Outcome::GoalFor : Outcome::GoalAgainst;
    }
    if (e.mode != core::PlayMode::PlayOn) {
        const PlaySituation s = classifyPlayMode(e.mode, our_side);
        // A kick-off restarts after a goal or a half, never as a possession's outcome.
        if (s.kind == Situation::KickOff) return Outcome::Unresolved;
        if (s.isSetPlay() || s.kind == Situation::Infringement)
            return s.ours ? Outcome::SetPlayOurs : Outcome::SetPlayTheirs;
        return Outcome::Unresolved;
    }
    if (e.owner_since > mark.kick_time) {
        if (e.owner == BallOwner::Opponent) return Outcome::Opponent;
        if (e.owner == BallOwner::Teammate) return Outcome::Teammate;
    }
    if (e.time - mark.kick_time >= timeout_cycles) return Outcome::Timeout;
    return std::nullopt;
}

}  // namespace fuzzball::agent::learned
