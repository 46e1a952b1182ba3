// What happened this cycle, as the decision layers need it: play-mode changes, referee
// messages, goals, who controls the ball and our own kicks. The learned decision
// detects the outcome of a pass / dribble / shot from these (who touches the ball next, goal,
// out of bounds) without looking at messages itself.
#pragma once

#include <optional>
#include <vector>

#include "core/messages/hear.hpp"
#include "core/play_mode.hpp"

namespace fuzzball::agent {

enum class BallOwner { Unknown, Self, Teammate, Opponent };

struct GameEvents {
    int time = 0;
    core::PlayMode mode = core::PlayMode::BeforeKickOff;
    core::PlayMode previous_mode = core::PlayMode::BeforeKickOff;
    bool mode_changed = false;
    // Referee messages heard since the previous decision (goal_l_1, goalie_catch_ball_r, ...).
    std::vector<core::msg::RefereeMessage> referee;
    int our_score = 0;
    int their_score = 0;
    bool goal_for = false;      // we scored since the previous decision
    bool goal_against = false;  // they scored
    // Who has the ball (nearest within the kickable area, from the world model) and since when.
    BallOwner owner = BallOwner::Unknown;
    int owner_unum = 0;          // teammate / opponent when identified
    int owner_since = 0;         // time the owner last changed
    // Our last kick (time; -1 never): the ball left our foot in the cycle after.
    int last_kick_time = -1;
    int cycles_in_mode = 0;      // cycles since the play mode last changed
};

}  // namespace fuzzball::agent
