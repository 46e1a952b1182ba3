// Named spdlog loggers of the agent layers ("net", "agent", "skills", "goalie"): created on
// first use with a stderr sink, level from setLogLevel (config / --debug).
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace fuzzball::agent {

std::shared_ptr<spdlog::logger> logger(const std::string& name);
// Level for every agent logger, existing and future; also prefixes lines with "TEAM_UNUM".
void setLogLevel(spdlog::level::level_enum level);

}  // namespace fuzzball::agent
