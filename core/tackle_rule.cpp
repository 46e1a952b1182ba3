// See tackle_rule.hpp.
#include "core/tackle_rule.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzball::core {

double tackleFailProbability(const Vec2& ball_rel, const ServerParams& sp, bool foul) {
    const double dist = ball_rel.x() > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
    if (std::fabs(dist) <= 1.0e-5) return 1.0;
    const double e = foul ? sp.foul_exponent : sp.tackle_exponent;
    return std::pow(std::fabs(ball_rel.x()) / dist, e) +
           std::pow(std::fabs(ball_rel.y()) / sp.tackle_width, e);
}

Vec2 tackleAccel(const Vec2& ball_rel, double body_rad, double dir_rad, const ServerParams& sp) {
    const double angle = std::clamp(dir_rad, deg2rad(sp.minmoment), deg2rad(sp.maxmoment));
    double eff = (sp.max_back_tackle_power +
                  (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - std::fabs(angle) / kPi)) *
                 sp.tackle_power_rate;
    eff *= 1.0 - 0.5 * (std::fabs(angleOf(ball_rel)) / kPi);
    return polar(eff, angle + body_rad);
}

}  // namespace fuzzball::core
