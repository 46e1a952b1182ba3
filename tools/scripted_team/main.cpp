// fuzzball-scripted-team: a team of simple scripted players, for matches before the real
// team exists and for server tests.
#include <CLI/CLI.hpp>

#include "tools/scripted_team/scripted_team.hpp"

int main(int argc, char** argv) {
    fuzzball::tools::ScriptedTeamOptions opt;
    CLI::App app{"Scripted RoboCup 2D players: chase the ball, kick toward the goal."};
    app.set_help_flag("--help", "print this help and exit");
    app.add_option("-h,--host", opt.host, "server host")->capture_default_str();
    app.add_option("-p,--port", opt.port, "server player port")->capture_default_str();
    app.add_option("-t,--team", opt.team, "team name")->capture_default_str();
    app.add_option("-n,--players", opt.players, "number of players (1..11)")
        ->check(CLI::Range(1, 11))
        ->capture_default_str();
    app.add_flag("!--no-goalie", opt.goalie, "connect the first player as a field player");
    app.add_flag("!--no-bye", opt.bye, "leave at time over without (bye), as helios-base's players do");
    app.add_option("--version", opt.version, "protocol version (15..19)")
        ->check(CLI::Range(15, 19))
        ->capture_default_str();
    app.add_option("--silence-timeout", opt.silence_timeout_s, "seconds of server silence before giving up")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    return fuzzball::tools::runScriptedTeam(opt);
}
