// See coach_app.hpp.
#include "coach/coach_app.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

#include "agent/client.hpp"
#include "agent/config_search.hpp"
#include "agent/log.hpp"
#include "coach/coach_brain.hpp"

namespace fuzzball::coach {

int runCoachApp(int argc, char** argv) {
    agent::ClientOptions opt;
    opt.port = 6002;
    std::string config_path;
    bool debug = false;
    CLI::App app{"Fuzzball online coach (RoboCup Soccer Simulation 2D)"};
    app.set_help_flag("--help", "print this help and exit");
    app.add_option("-h,--host", opt.host, "server host")->capture_default_str();
    app.add_option("-p,--port", opt.port, "server online-coach port (server::olcoach_port)")
        ->capture_default_str();
    app.add_option("-t,--team", opt.team, "team name of the players")->capture_default_str();
    app.add_option("--config", config_path, "team configuration (default: as fuzzball-player finds it)");
    app.add_flag("--debug", debug, "log at debug level");
    app.add_option("--ready-file", opt.ready_file, "write 'SIDE 0' here once connected");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 1;
    }
    // The players' search (--config, the XDG folder, the installed share folder, the source
    // tree), so that the coach reads the team's file.
    const auto found = agent::findTeamConfig(agent::configSearchInputs(config_path));
    if (!found) {
        std::cerr << found.error().message << "\n";
        return 3;
    }
    config_path = *found;
    auto config = loadCoachConfig(config_path);
    if (!config) {
        std::cerr << "bad team configuration:\n" << config.error().message << "\n";
        return 3;
    }
    agent::setLogLevel(debug ? spdlog::level::debug : spdlog::level::from_str(config->team.log_level));
    // Its type choices and the connection are worth seeing at the default level.
    if (!debug) {
        for (const char* name : {"net", "coach"})
            if (spdlog::get_level() > spdlog::level::info) agent::logger(name)->set_level(spdlog::level::info);
    }
    opt.version = 19;
    opt.server_wait_seconds = config->team.server_wait_seconds;
    // The eye gives a see_global every cycle: who is on the field, and the server's pulse
    // for the silence timeout (in synch mode also the think the server then waits for).
    opt.after_init = {"(eye on)"};
    opt.decide_on_see_global = true;
    const agent::ClientExit exit = agent::runClient(
        opt, [&](const core::msg::InitReply&) -> std::unique_ptr<agent::Brain> {
            return std::make_unique<CoachBrain>(*config, opt.team);
        });
    switch (exit) {
        case agent::ClientExit::Finished: return 0;
        case agent::ClientExit::NoServer: return 1;
        case agent::ClientExit::ServerSilent: return 2;
        case agent::ClientExit::SetupFailed: return 3;
    }
    return 1;
}

}  // namespace fuzzball::coach
