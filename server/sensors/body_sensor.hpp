// sense_body (reference 2.7) and fullstate (2.9) messages for one player.
#pragma once

#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

std::string senseBodyMessage(const World& w, const Player& p);
std::string fullstateMessage(const World& w, const Player& p);
// The pmode of fullstate: goalie_catch_ball_X while a goalie holds the ball in free_kick_X.
std::string_view fullstatePlayModeName(const World& w);

}  // namespace fuzzball::server
