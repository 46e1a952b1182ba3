// The command line shared by fuzzball-player and fuzzball-goalie, in the style of 2D teams:
//   -h/--host HOST  -p/--port PORT  -t/--team NAME  --config FILE  --log-dir DIR  --debug
//   --version 15..19  --stats-file FILE  --ready-file FILE   (--help for help)
// It loads config/team.yaml (validated), connects, plays and maps the exits to codes:
// 0 game over or signal, 1 no server / refused / bad config, 2 the server went silent.
#pragma once

#include <functional>
#include <memory>

#include "agent/agent_base.hpp"
#include "agent/client.hpp"

namespace fuzzball::agent {

using AgentFactory =
    std::function<std::unique_ptr<Brain>(const AgentSetup&, const core::msg::InitReply&)>;

int runPlayerApp(int argc, char** argv, bool goalie, const AgentFactory& factory);

// Summary of a ClientStats as one JSON object (means and 99th percentiles in microseconds).
std::string statsJson(const ClientStats& s, const std::string& team, int unum, bool goalie);

}  // namespace fuzzball::agent
