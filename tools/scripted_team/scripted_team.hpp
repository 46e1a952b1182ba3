// Runs N scripted players of one team against an rcssserver-compatible server over UDP
// (Boost.Asio, one thread). In synch mode each (think) is answered with the commands and
// (done); otherwise the players act on each sense_body.
#pragma once

#include <string>

namespace fuzzball::tools {

struct ScriptedTeamOptions {
    std::string host = "127.0.0.1";
    int port = 6000;
    std::string team = "Scripted";
    int players = 11;        // the first one is the goalie when `goalie` is set
    bool goalie = true;
    bool bye = true;  // say (bye) at time over; without it the players just go, as helios-base's do
    int version = 19;
    double silence_timeout_s = 10.0;  // give up when the server says nothing this long
};

// Plays until the game is over (time_over) and returns 0; 1 when the server does not answer
// or vanishes, with the reason logged.
int runScriptedTeam(const ScriptedTeamOptions& options);

}  // namespace fuzzball::tools
