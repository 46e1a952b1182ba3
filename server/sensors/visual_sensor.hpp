// The player's `see` message (reference 2.2-2.6): landmarks, ball, players, lines, with the
// v18+ observation model (quantisation around the focus point, probabilistic velocity and
// uniform-number fields between the far and too-far lengths) or the Gaussian model.
#pragma once

#include <random>
#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

std::string seeMessage(const World& w, const Player& self, physics::Rng& rng);
// View angle (radians) of a player in synch-see mode.
double viewAngle(const World& w, const Player& p);
// Cycles between two see messages in synch-see mode (1/2/3).
int seeInterval(const Player& p);

}  // namespace fuzzball::server
