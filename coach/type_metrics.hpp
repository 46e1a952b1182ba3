// What a heterogeneous player type is worth to a role: its real top speed and the speed it
// can hold on its stamina, from the player_type and server_param figures.
#pragma once

#include "core/params.hpp"

namespace fuzzball::coach {

struct TypeMetrics {
    // min(player_speed_max, max_dash_power * dash_power_rate * effort_max / (1 - player_decay)):
    // the terminal speed of full-power dashes, capped by the type's speed limit (m/cycle).
    double speed = 0.0;
    // The same for a dash of stamina_inc_max power, which the stamina recovers every cycle:
    // the speed the type can run at for the whole game without tiring (m/cycle).
    double stamina = 0.0;
    // kickable_margin (m): a wider kickable area controls the ball more easily.
    double kick = 0.0;
};

TypeMetrics typeMetrics(const core::PlayerType& type, const core::ServerParams& sp);

}  // namespace fuzzball::coach
