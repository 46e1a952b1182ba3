// Where rcssserver puts its logs: game_log_dir / text_log_dir with a fixed, dated or
// team-derived file name (reference 7.2, 7.3).
#pragma once

#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

std::string dateStamp(const std::string& format);
// "TeamA_0-vs-TeamB_1" ("null" for a missing team).
std::string matchName(const World& w);
std::string joinDir(const std::string& dir, const std::string& file);

}  // namespace fuzzball::server
