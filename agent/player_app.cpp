// See player_app.hpp.
#include "agent/player_app.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <thread>

#include "agent/config_search.hpp"
#include "agent/log.hpp"

namespace fuzzball::agent {

namespace {

double percentile(std::vector<uint32_t> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
    return v[i];
}
double mean(const std::vector<uint32_t>& v) {
    if (v.empty()) return 0.0;
    return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

// Replaces `path` (the --config value, maybe "") with the team.yaml to use. Returns the exit
// code when the program is to stop here (a query answered, or nothing found), else -1.
int resolveConfig(std::string& path, bool which_config, bool config_places) {
    const ConfigSearchInputs search = configSearchInputs(path);
    if (config_places) {
        for (const auto& p : configPlaces(search)) std::cout << p.file.string() << '\t' << p.origin << '\n';
        return 0;
    }
    // A configuration that cannot be used is a setup failure (3), like a bad vector file:
    // starting the player again cannot help (scripts/start.sh stops the team on it).
    const auto found = findTeamConfig(search);
    if (!found) {
        std::cerr << found.error().message << "\n";
        return 3;
    }
    path = *found;
    if (!which_config) return -1;
    std::cout << path << "\n";
    return 0;
}

// start.sh starts a team's eleven processes at once, and the field players must connect after
// the goalie (the server numbers players in the order their inits arrive): each waits here,
// already started, for the goalie's ready file. False if it did not appear within the limit.
bool waitForFile(const std::string& path, std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    std::error_code ec;
    while (!(std::filesystem::file_size(path, ec) > 0 && !ec)) {
        if (std::chrono::steady_clock::now() >= end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

}  // namespace

std::string statsJson(const ClientStats& s, const std::string& team, int unum, bool goalie) {
    std::ostringstream o;
    o << "{\"team\":\"" << team << "\",\"unum\":" << unum << ",\"goalie\":" << (goalie ? "true" : "false")
      << ",\"cycles\":" << s.cycles << ",\"cycle_cpu_us_mean\":" << mean(s.cycle_cpu_ns) / 1000.0
      << ",\"cycle_cpu_us_p99\":" << percentile(s.cycle_cpu_ns, 0.99) / 1000.0
      << ",\"decide_us_mean\":" << mean(s.decide_ns) / 1000.0
      << ",\"decide_us_p99\":" << percentile(s.decide_ns, 0.99) / 1000.0
      << ",\"decide_us_max\":" << percentile(s.decide_ns, 1.0) / 1000.0
      << ",\"total_cpu_s\":" << s.total_cpu_s << ",\"peak_rss_kb\":" << s.peak_rss_kb
      << ",\"errors\":" << s.errors << ",\"warnings\":" << s.warnings
      << ",\"unparsable\":" << s.unparsable << "}";
    return o.str();
}

namespace {

// What the command line says, beyond the client's own options.
struct PlayerArgs {
    ClientOptions client;
    std::string config_path, log_dir, stats_file, after_file, learning_mode, vectors_dir;
    bool debug = false, which_config = false, config_places = false;
};

// Fills `a` from the command line; returns the exit code when the program is to stop here
// (--help, a parse error), else -1.
int parseArgs(int argc, char** argv, PlayerArgs& a) {
    ClientOptions& opt = a.client;
    CLI::App app{opt.goalie ? "Fuzzball goalie (RoboCup Soccer Simulation 2D)"
                            : "Fuzzball field player (RoboCup Soccer Simulation 2D)"};
    app.set_help_flag("--help", "print this help and exit");
    app.add_option("-h,--host", opt.host, "server host")->capture_default_str();
    app.add_option("-p,--port", opt.port, "server player port")->capture_default_str();
    app.add_option("-t,--team", opt.team, "team name (1..15 of A-Z a-z 0-9 _ + -)")->capture_default_str();
    app.add_option("--config", a.config_path,
                   "team configuration (default: the first of --config-places that exists)");
    app.add_flag("--which-config", a.which_config, "print the team configuration it would use and exit");
    app.add_flag("--config-places", a.config_places,
                 "print the places searched for team.yaml without --config, in order, and exit");
    app.add_option("--log-dir", a.log_dir, "write a per-cycle trace TEAM_NN.trace here");
    app.add_flag("--debug", a.debug, "log at debug level");
    app.add_option("--version", opt.version, "protocol version (15..19)")
        ->check(CLI::Range(15, 19))
        ->capture_default_str();
    app.add_option("--stats-file", a.stats_file, "write per-cycle cost figures (JSON) here at exit");
    app.add_option("--ready-file", opt.ready_file, "write 'SIDE UNUM' here once connected");
    app.add_option("--after", a.after_file, "send the init only once this file is written (at most 30 s)");
    // Settings of the learned decision (agent/learned), handed over in the TeamConfig.
    app.add_option("--learning", a.learning_mode, "learned decision: on (learn) or off (frozen vectors)")
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option("--vectors", a.vectors_dir, "learned decision: folder of the player_NN.yaml vectors");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 1;
    }
    return -1;
}

bool validTeamName(const std::string& n) {
    if (n.empty() || n.size() > 15) return false;
    return std::all_of(n.begin(), n.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '+' || c == '-';
    });
}

int exitCode(ClientExit exit) {
    switch (exit) {
        case ClientExit::Finished: return 0;
        case ClientExit::NoServer: return 1;
        case ClientExit::ServerSilent: return 2;
        case ClientExit::SetupFailed: return 3;
    }
    return 1;
}

}  // namespace

int runPlayerApp(int argc, char** argv, bool goalie, const AgentFactory& factory) {
    PlayerArgs a;
    a.client.goalie = goalie;
    if (const int code = parseArgs(argc, argv, a); code >= 0) return code;
    ClientOptions& opt = a.client;
    if (!validTeamName(opt.team)) {
        std::cerr << "invalid team name '" << opt.team << "': 1..15 characters of A-Z a-z 0-9 _ + -\n";
        return 1;
    }
    // Waits before the configuration is read, so that a broken one is reported once, by the
    // goalie, not by each of the ten waiting field players (start.sh stops them silently).
    if (!a.after_file.empty() && !waitForFile(a.after_file, std::chrono::seconds(30))) {
        std::cerr << a.after_file << " was not written within 30 s; not connecting\n";
        return 1;
    }
    if (const int code = resolveConfig(a.config_path, a.which_config, a.config_places); code >= 0) return code;
    auto config = loadTeamConfig(a.config_path);
    if (!config) {
        std::cerr << "bad team configuration:\n" << config.error().message << "\n";
        return 3;
    }
    config->learning_mode = a.learning_mode;
    config->vectors_dir = a.vectors_dir;
    setLogLevel(a.debug ? spdlog::level::debug : spdlog::level::from_str(config->log_level));
    // Connection messages (connected / game over) are worth seeing at the default level.
    if (!a.debug && spdlog::get_level() > spdlog::level::info) logger("net")->set_level(spdlog::level::info);
    opt.server_wait_seconds = config->server_wait_seconds;
    opt.see_wait_ms = config->see_wait_ms;

    AgentSetup setup;
    setup.config = *config;
    setup.team = opt.team;
    setup.version = opt.version;
    setup.log_dir = a.log_dir;
    int unum = 0;
    ClientStats stats;
    const ClientExit exit = runClient(
        opt,
        [&](const core::msg::InitReply& init) {
            unum = init.unum;
            return factory(setup, init);
        },
        a.stats_file.empty() ? nullptr : &stats);
    if (!a.stats_file.empty() && unum > 0) {
        std::ofstream f(a.stats_file);
        f << statsJson(stats, opt.team, unum, goalie) << "\n";
    }
    return exitCode(exit);
}

}  // namespace fuzzball::agent
