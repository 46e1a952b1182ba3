// Getting open while we have the ball: a field player near the ball moves his formation
// point, by up to the formation's open radius, to where a pass from the ball would reach
// him with the widest margin over every opponent. The margin is read from the intercept
// table of that pass, as the pass evaluator reads it, so the spot is one the passer will
// find safe.
#pragma once

#include <optional>

#include "core/geometry.hpp"
#include "skills/ball_options.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::agent {

struct Formation;

// The receiving spot near `target` (team frame; `offside_x`: the line, nothing: ignore it).
// `target` itself when getting open is off, the ball is unknown, too far or too near, or no
// spot nearby is better by more than the way there costs.
core::Vec2 openPoint(const Formation& f, const skills::OptionParams& pass,
                     const skills::WorldView& w, const core::Vec2& target,
                     std::optional<double> offside_x);

}  // namespace fuzzball::agent
