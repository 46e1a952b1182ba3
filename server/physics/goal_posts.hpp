// Goal-post handling of one moving object in one step (reference 4.2 "Goal posts"): push an
// object that overlaps its nearest post out, then follow the straight step and bounce
// elastically off any post it would hit on the way.
#pragma once

#include "core/geometry.hpp"
#include "core/params.hpp"
#include "server/physics/physics.hpp"

namespace fuzzball::server::physics {

struct PostStep {
    Vec2 pos;  // where the object ends the step (before decay)
    Vec2 vel;  // its velocity afterwards (direction changed by bounces)
    bool collided = false;
};

// `pos`/`vel` after noise and wind; `size` is the object's radius.
PostStep stepWithPosts(Vec2 pos, Vec2 vel, double size, const core::ServerParams& sp, Rng& rng);

}  // namespace fuzzball::server::physics
