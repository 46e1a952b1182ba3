// Where a ball sent off at a given velocity goes, and whether our team gets it first: the
// value by which tackles and clearances rank the pushes they could give the ball. A push a
// teammate reaches before every opponent beats any that merely goes far, since a clearance
// the opponents collect comes straight back.
#pragma once

#include "skills/world_view.hpp"

namespace fuzzball::skills {

struct PushJudgement {
    bool ours = false;      // a teammate (not the pusher) is first by more than a cycle
    Vec2 rest{0.0, 0.0};    // where the ball would stop, untouched
    double value = 0.0;     // 1000 if ours, plus the rest x (off the pitch: half the gain)
};

// The ball leaves its current position at `ball_vel` (the velocity just after the kick or
// tackle); the pusher is not counted (a tackler stands frozen, a kicker is behind the ball).
PushJudgement judgePush(const WorldView& w, const Vec2& ball_vel);

}  // namespace fuzzball::skills
