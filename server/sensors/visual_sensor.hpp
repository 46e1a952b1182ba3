// The player's `see` message (reference 2.2-2.6): landmarks, ball, players, lines, with the
// observation model of the client's protocol (v18+: quantisation around the focus point, the
// player type's far lengths; older: around the player, fixed far lengths) or the Gaussian one;
// low quality (classic timing only) gives names and directions.
#pragma once

#include <random>
#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

std::string seeMessage(const World& w, const Player& self, physics::Rng& rng);
// View angle (radians) of a player (synch-see or classic timing).
double viewAngle(const World& w, const Player& p);
// Between two see messages: cycles in synch-see mode (1/2/3), else visual ticks (1..8).
int seeInterval(const Player& p);

}  // namespace fuzzball::server
