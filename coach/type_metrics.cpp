// See type_metrics.hpp.
#include "coach/type_metrics.hpp"

#include <algorithm>

namespace fuzzball::coach {

namespace {

// Terminal speed of a dash of `power` every cycle: v = v * decay + accel, accel = power *
// dash_power_rate * effort, so v = accel / (1 - decay); the server caps it at speed max.
double terminalSpeed(const core::PlayerType& t, double power) {
    const double decay_gap = std::max(1e-6, 1.0 - t.player_decay);
    const double accel = power * t.dash_power_rate * t.effort_max;
    return std::min(t.player_speed_max, accel / decay_gap);
}

}  // namespace

TypeMetrics typeMetrics(const core::PlayerType& type, const core::ServerParams& sp) {
    TypeMetrics m;
    m.speed = terminalSpeed(type, sp.max_dash_power);
    m.stamina = terminalSpeed(type, std::min(type.stamina_inc_max, sp.max_dash_power));
    m.kick = type.kickable_margin;
    return m;
}

}  // namespace fuzzball::coach
