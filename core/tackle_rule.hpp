// The tackle rule, shared by the server (which draws the outcome) and the players (who judge
// whether a tackle is worth it): the chance to miss and the push a hit gives the ball.
#pragma once

#include "core/geometry.hpp"
#include "core/params.hpp"

namespace fuzzball::core {

// (|x| / d)^e + (|y| / tackle_width)^e for the ball at `ball_rel` (body frame), d =
// tackle_dist in front and tackle_back_dist behind (0: 1, a miss), e = tackle_exponent or,
// for an intentional foul, foul_exponent. 1 or more: a sure miss.
double tackleFailProbability(const Vec2& ball_rel, const ServerParams& sp, bool foul);

// The push of a successful tackle toward `dir_rad` (body frame, clamped to the moment range),
// global, without the noise: (max_back_tackle_power + (max_tackle_power -
// max_back_tackle_power)(1 - |dir|/pi)) * tackle_power_rate * (1 - 0.5 |angle(ball_rel)|/pi).
Vec2 tackleAccel(const Vec2& ball_rel, double body_rad, double dir_rad, const ServerParams& sp);

}  // namespace fuzzball::core
