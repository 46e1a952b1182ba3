// fuzzball-server: an rcssserver-19-compatible soccer simulator. Command line as rcssserver
// (server::NAME=VALUE, player::NAME=VALUE) plus --seed N and --help.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <boost/asio.hpp>
#include <csignal>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "core/messages/common.hpp"
#include "core/params.hpp"
#include "server/net/udp_server.hpp"
#include "server/simulation.hpp"
#include "server/timer/timer.hpp"

namespace {

using namespace fuzzball;

void printHelp() {
    std::cout <<
        "Usage: fuzzball-server [server::NAME=VALUE ...] [player::NAME=VALUE ...] [--seed N]\n"
        "                       [--bind ADDRESS] [--help]\n\n"
        "An rcssserver 19 compatible RoboCup Soccer Simulation 2D server.\n\n"
        "  server::NAME=VALUE  set a server parameter (same names as rcssserver 19)\n"
        "  player::NAME=VALUE  set a heterogeneous-player parameter\n"
        "  --seed N            seed of the game's random generator (default: current time);\n"
        "                      with the same seed and inputs a game is reproducible\n"
        "  --bind ADDRESS      address to listen on (default 0.0.0.0)\n"
        "  --wait-for-players N  synch mode: before the first step, send nothing until N\n"
        "                      players are connected (at most --wait-for-players-s, default 15),\n"
        "                      then step without pauses: a seeded game does not depend on\n"
        "                      when each player connected (docs/server.md)\n"
        "  --wait-for-players-s S  the longest wait for them, in seconds\n"
        "  --classic-see-phase K  where (0..2) the first step of the game falls in the 300 ms\n"
        "                      period of the visual ticks of players not in synch_see (default:\n"
        "                      wherever the steps since the start put it, as in rcssserver)\n"
        "  --penalty-draw G,F  the penalty shoot-out's goal and first taker, l or r each\n"
        "                      (default: drawn), to replay a recording of rcssserver\n"
        "  --keepaway-spots FILE  keepaway's reset spots, lines 'TIME l|r UNUM X Y' (default:\n"
        "                      drawn), to replay a recording of rcssserver\n"
        "  --help              this text\n\n"
        "Ports: server::port (players, 6000), server::coach_port (trainer, 6001),\n"
        "server::olcoach_port (online coaches, 6002). Synchronous mode: server::synch_mode=1.\n\n"
        "Server parameters:\n";
    int col = 0;
    for (const auto& p : core::serverParamInfo()) {
        std::cout << "  " << p.name;
        if (++col % 3 == 0) std::cout << '\n';
    }
    std::cout << "\n\nPlayer parameters:\n";
    col = 0;
    for (const auto& p : core::playerParamInfo()) {
        std::cout << "  " << p.name;
        if (++col % 3 == 0) std::cout << '\n';
    }
    std::cout << '\n';
}

// --penalty-draw G,F: the shoot-out's goal and first taker, l or r each.
bool parsePenaltyDraw(const std::string& v, server::SimulationOptions& opt) {
    const auto side = [&](std::size_t i) { return core::msg::sideFromText(std::string_view(v).substr(i, 1)); };
    if (v.size() != 3 || v[1] != ',' || !side(0) || !side(2)) {
        std::cerr << "fuzzball-server: --penalty-draw needs G,F (l or r each), got '" << v << "'\n";
        return false;
    }
    opt.penalty_goal = *side(0);
    opt.penalty_first = *side(2);
    return true;
}

// --keepaway-spots FILE: lines "TIME SIDE UNUM X Y", SIDE l or r.
bool readKeepawaySpots(const std::string& path, server::SimulationOptions& opt) {
    std::ifstream in(path);
    if (!in) {
        std::cerr << "fuzzball-server: --keepaway-spots: cannot read '" << path << "'\n";
        return false;
    }
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        std::istringstream fields(text);
        int time = 0, unum = 0;
        std::string side, rest;
        double x = 0.0, y = 0.0;
        if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (!(fields >> time >> side >> unum >> x >> y) || (fields >> rest) || (side != "l" && side != "r") ||
            unum < 1 || unum > 11) {
            std::cerr << "fuzzball-server: --keepaway-spots: " << path << ":" << line
                      << ": expected 'TIME l|r UNUM X Y' (UNUM 1..11), got '" << text << "'\n";
            return false;
        }
        opt.keepaway_spots[time][server::World::index(side == "l" ? server::Side::Left : server::Side::Right, unum)] = core::Vec2(x, y);
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    auto server_log = spdlog::stdout_color_mt("server");
    spdlog::stdout_color_mt("net");
    server::SimulationOptions opt;
    bool seed_given = false;
    std::string bind = "0.0.0.0";
    server::StartHold hold;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            printHelp();
            return 0;
        }
        if (a == "--wait-for-players" || a == "--wait-for-players-s" || a == "--classic-see-phase") {
            int v = -1;
            try {
                size_t used = 0;
                if (i + 1 < argc) v = std::stoi(argv[i + 1], &used);
                if (i + 1 >= argc || used != std::string(argv[i + 1]).size()) v = -1;
            } catch (const std::exception&) {
                v = -1;
            }
            const int max = a == "--wait-for-players" ? 22 : a == "--classic-see-phase" ? 2 : 1 << 30;
            if (v < 0 || v > max) {
                std::cerr << "fuzzball-server: " << a << " needs a number"
                          << (a == "--wait-for-players" ? " of players (0..22)"
                              : a == "--classic-see-phase" ? " 0..2" : " of seconds") << '\n';
                return 2;
            }
            ++i;
            if (a == "--classic-see-phase") opt.classic_see_phase = v;
            else if (a == "--wait-for-players") hold.players = v;
            else hold.limit = std::chrono::seconds(v);
            continue;
        }
        if (a == "--keepaway-spots") {
            if (!readKeepawaySpots(i + 1 < argc ? argv[++i] : "", opt)) return 2;
            continue;
        }
        if (a == "--penalty-draw") {
            if (!parsePenaltyDraw(i + 1 < argc ? argv[++i] : "", opt)) return 2;
            continue;
        }
        if (a == "--seed" || a == "--bind") {
            if (i + 1 >= argc) {
                std::cerr << "fuzzball-server: " << a << " needs a value\n";
                return 2;
            }
            const std::string v = argv[++i];
            if (a == "--bind") {
                bind = v;
                continue;
            }
            try {
                size_t used = 0;
                const unsigned long s = std::stoul(v, &used);
                if (used != v.size()) throw std::invalid_argument(v);
                opt.seed = static_cast<unsigned>(s);
                seed_given = true;
            } catch (const std::exception&) {
                std::cerr << "fuzzball-server: --seed needs a non-negative integer, got '" << v << "'\n";
                return 2;
            }
            continue;
        }
        const size_t eq = a.find('=');
        const bool is_server = a.rfind("server::", 0) == 0;
        const bool is_player = a.rfind("player::", 0) == 0;
        if ((!is_server && !is_player) || eq == std::string::npos) {
            std::cerr << "fuzzball-server: unknown argument '" << a << "' (see --help)\n";
            return 2;
        }
        const std::string name = a.substr(8, eq - 8), value = a.substr(eq + 1);
        auto r = is_server ? core::setServerParam(opt.sp, name, value)
                           : core::setPlayerParam(opt.pp, name, value);
        if (!r) {
            std::cerr << "fuzzball-server: " << r.error().message << '\n';
            return 2;
        }
    }
    if (!seed_given) opt.seed = static_cast<unsigned>(std::time(nullptr));
    std::cout << "fuzzball-server (rcssserver-19 compatible)\nSimulator Random Seed: " << opt.seed
              << std::endl;

    boost::asio::io_context io;
    std::unique_ptr<server::UdpServer> net;
    try {
        net = std::make_unique<server::UdpServer>(io, bind, opt.sp.port, opt.sp.coach_port,
                                                  opt.sp.olcoach_port);
    } catch (const std::exception& e) {
        std::cerr << "fuzzball-server: cannot open the UDP ports: " << e.what() << '\n';
        return 1;
    }
    // Synch mode: the players' datagrams of a cycle are executed in player order.
    opt.order_commands = opt.sp.synch_mode;
    server::Simulation sim(opt, *net);
    net->attach(&sim);
    net->start();

    std::unique_ptr<server::Timer> timer;
    if (opt.sp.synch_mode) timer = std::make_unique<server::SynchTimer>(io, sim, hold);
    else timer = std::make_unique<server::RealTimeTimer>(io, sim);

    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int sig) {
        if (ec) return;
        server_log->info("signal {}: closing the logs", sig);
        timer->stop();
    });
    timer->run();
    sim.finish();
    return 0;
}
