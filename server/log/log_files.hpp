// Where rcssserver puts its logs: game_log_dir / text_log_dir with a fixed, dated or
// team-derived file name (reference 7.2, 7.3).
#pragma once

#include <ctime>
#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

// strftime of `when` (local time).
std::string dateStamp(const std::string& format, std::time_t when);
// "TeamA_0-vs-TeamB_1" ("null" for a missing team, the online coach's name after the team
// name when it gave one, "_PENALTIES[w]" after each score when a level game went to
// penalties).
std::string matchName(const World& w);
std::string joinDir(const std::string& dir, const std::string& file);

}  // namespace fuzzball::server
