// Marking when the ball is not ours: which opponent each of our field players marks and where
// it stands to do it. Every player computes the same assignment from its own view: the most
// dangerous opponents (nearest our goal) first, each to the nearest free teammate whose zone
// (grown by a margin) holds him; the teammate going for the ball marks nobody.
#pragma once

#include <optional>

#include "core/geometry.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::agent {

struct Formation;

// The opponent (index into w.opponents) self marks, if any.
std::optional<size_t> assignedMark(const Formation& f, const skills::WorldView& w);

// Where a marker of `opp` stands: goal-side of him at the cover distance, turned toward the
// ball by the formation's share so that the pass to him is blocked too.
core::Vec2 markPoint(const Formation& f, const core::Vec2& opp, const core::Vec2& ball);

// Moves `p` away from teammates standing closer than the formation's spacing to it (no two
// players on one spot); the one nearer the point keeps it.
core::Vec2 keepSpacing(const Formation& f, const skills::WorldView& w, const core::Vec2& p);

}  // namespace fuzzball::agent
