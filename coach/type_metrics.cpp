// See type_metrics.hpp.
#include "coach/type_metrics.hpp"

#include <algorithm>

namespace fuzzball::coach {

TypeMetrics typeMetrics(const core::PlayerType& type, const core::ServerParams& sp) {
    TypeMetrics m;
    m.speed = type.terminalSpeed(sp.max_dash_power);
    m.stamina = type.terminalSpeed(std::min(type.stamina_inc_max, sp.max_dash_power));
    m.kick = type.kickable_margin;
    return m;
}

}  // namespace fuzzball::coach
