// The trainer's views of the whole field: (see_global T ...) each cycle with eye on, and the
// (ok look T ...) reply.
#pragma once

#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

std::string seeGlobalMessage(const World& w);
std::string lookMessage(const World& w);

}  // namespace fuzzball::server
