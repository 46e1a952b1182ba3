// Who goes for the ball (thesis 3.5.1): each player scores itself and the teammates it sees
// (intercept cycles minus a weighted fuzzy position value) and leads the attack on the ball
// when its own score is the best; ties go to the lower uniform number, and the current
// chaser keeps the ball unless clearly beaten, so two teammates do not chase for long.
#pragma once

#include "agent/team_config.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::agent {

// Fuzzy position value in [0, 1] of a player at `pos` facing `body_rad` (if known) for the
// ball: rules over {near, far} distance to the ball and {facing, away} orientation, and a
// bonus for being goal-side (between the ball and our goal).
double positionValue(const core::Vec2& pos, std::optional<double> body_rad, const core::Vec2& ball);

struct ChaseJudgement {
    bool chase = false;
    double self_score = 0.0;
    double best_other_score = 1e9;
    int best_other_unum = 0;
    int self_cycles = 0;
};

ChaseJudgement judgeChase(const skills::WorldView& w, const RoleParams& p, bool chasing_now);

// The second presser against a dribble: with an opponent holding the ball, who of us (but
// the chaser `chaser_unum` and the goalies) first reaches the holder's run from the ball
// straight at our goal centre at p.second_presser_run_speed m/cycle, and where. Every player rates itself
// and its teammates alike (no turns), so the views agree.
struct DribbleBlock {
    bool self_blocks = false;
    core::Vec2 point = core::Vec2::Zero();  // self's meeting point on the run
};
DribbleBlock judgeDribbleBlock(const skills::WorldView& w, const RoleParams& p, int chaser_unum);

}  // namespace fuzzball::agent
