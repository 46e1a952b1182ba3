// What became of a possession decision (thesis 3.5.2), and the reward it earns. The
// decision module watches GameEvents after each executed choice: who touches the ball next,
// goals, play-mode changes, and a time-out; the choosing player's next decision resolves it
// as "self". Rewards:
//   pass    completed forward: pass_backward_start .. pass_forward_max in proportion to the
//           gain (full at pass_full_gain_m); completed backward: pass_backward_start down to
//           pass_backward_min; intercepted / their ball / goal against: pass_intercepted;
//   dribble kept (self, teammate, goal): dribble_max * cos(angle to the goal), so +4.5
//           straight at it, 0 perpendicular, down to -4.5 away; lost: dribble_lost;
//   shoot   goal: shoot_goal; opponents' ball: shoot_lost; otherwise 0;
//   own set play / teammate after a shot / self after a pass or shot: 0;
//   time-out: rewards.timeout. Unresolved (half time, time over, drop ball): no update.
// On top of these (not for a time-out): progress_per_m per metre gained while the ball stays
// ours, and lost_depth_extra times the depth in our half of a loss.
#pragma once

#include <optional>
#include <string_view>

#include "agent/decision.hpp"
#include "agent/learned/learning_config.hpp"

namespace fuzzball::agent::learned {

enum class Outcome {
    Self,           // the same player decides again (still has the ball)
    Teammate,       // a teammate controls the ball next
    Opponent,       // an opponent controls it next
    GoalFor,
    GoalAgainst,
    SetPlayOurs,    // out of bounds / foul etc., our ball
    SetPlayTheirs,  // ... their ball
    Timeout,
    Unresolved,     // the game stopped (half time, time over, drop ball): no update
};
std::string_view outcomeName(Outcome o);

// Terminal outcomes end the episode (max_a' Q(s',a') = 0); "self" continues into the
// player's next decision.
inline bool isTerminal(Outcome o) { return o != Outcome::Self; }

// What the reward depends on, captured when the choice is made.
struct PossessionFacts {
    Activity activity = Activity::Dribble;
    double kick_x = 0.0;        // ball x (team frame) at the decision
    double goal_cos = 1.0;      // dribble: cos(angle between the direction and the goal path)
};

// The reward of an outcome; `receive_x` is the ball's x when a teammate got it (pass) or
// when the goal was scored. Nothing for Unresolved.
std::optional<double> rewardFor(const PossessionFacts& f, Outcome o, double receive_x,
                                const RewardConfig& r);

// The pass reward for a completed pass gaining `gain_m` metres toward their goal.
double passReward(double gain_m, const RewardConfig& r);

// The state of the game when the decision was executed, and what it is now: returns the
// outcome if one is visible this cycle. `now_time - kick_time` counts for the time-out.
struct PendingMark {
    int kick_time = 0;
    int our_score = 0;
    int their_score = 0;
};
std::optional<Outcome> detectOutcome(const PendingMark& mark, const GameEvents& now,
                                     core::msg::Side our_side, int timeout_cycles);

}  // namespace fuzzball::agent::learned
