// The choices with the ball that no decision learns or weighs: clearing it upfield, and
// what a player does when it has no safe option at all. Shared by the if-else and the
// learned decision and by the brain's contested clear, so they behave alike.
#pragma once

#include "agent/decision.hpp"

namespace fuzzball::agent {

// An opponent within pressed_m of the ball.
bool isPressed(const skills::WorldView& w, double pressed_m);

// Kick the ball hard upfield, away from our goal.
BallDecision clearDecision(const skills::WorldView& w);

// No safe pass, dribble or shot: clear the ball from our half, else keep it (hold) and
// wait for an option.
BallDecision nothingSafeDecision(const skills::WorldView& w);

}  // namespace fuzzball::agent
