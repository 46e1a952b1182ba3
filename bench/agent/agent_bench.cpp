// fuzzball-bench-agent: the team's cost per player. Starts fuzzball-server in synch mode (or
// --server PATH), our 11 (goalie + 10 players, each with --stats-file) against a second
// Fuzzball or the scripted baseline, kicks off as trainer (server::coach_w_referee, so it
// works without auto mode), plays for --seconds of wall time, then stops the players with
// SIGTERM (their clean-exit path writes the stats) and prints, per player and overall:
// CPU per cycle (mean, 99th percentile), Brain::decide time (mean, 99th percentile, max),
// peak RSS. Figures only, nothing asserted. --config TEAM.yaml runs our side with another
// team configuration (e.g. the learned decision).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

bool portFree(int port) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    close(fd);
    return ok;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& out) {
    const pid_t pid = fork();
    if (pid == 0) {
        FILE* f = std::fopen(out.c_str(), "w");
        if (f) {
            dup2(fileno(f), 1);
            dup2(fileno(f), 2);
        }
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

// A trainer that only kicks off: (init (version 19)) on the coach port, then (start).
bool kickOff(int coach_port) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(coach_port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const char init[] = "(init (version 19))";
    sendto(fd, init, sizeof init, 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
    timeval tv{2, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    char buf[8192];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = recvfrom(fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    bool ok = n > 0 && std::strncmp(buf, "(init ok)", 9) == 0;
    if (ok) {
        const char start[] = "(start)";
        sendto(fd, start, sizeof start, 0, reinterpret_cast<sockaddr*>(&from), len);
    }
    close(fd);
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    std::string bin = fs::path(fs::canonical("/proc/self/exe")).parent_path().string();
    std::string server;
    std::string opponent = "self";
    std::string config;  // our team's configuration (e.g. decision: learned); default: the shipped one
    double seconds = 30.0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
        else if (a == "--server" && i + 1 < argc) server = argv[++i];
        else if (a == "--opponent" && i + 1 < argc) opponent = argv[++i];
        else if (a == "--bin" && i + 1 < argc) bin = argv[++i];
        else if (a == "--config" && i + 1 < argc) config = argv[++i];
        else {
            std::cout << "usage: fuzzball-bench-agent [--seconds S] [--opponent self|baseline] "
                         "[--server PATH] [--bin DIR] [--config TEAM.yaml]\n";
            return a == "--help" ? 0 : 2;
        }
    }
    if (server.empty()) server = bin + "/fuzzball-server";
    int port = 0;
    for (int p = 24000; p < 60000; p += 7)
        if (portFree(p) && portFree(p + 1) && portFree(p + 2)) {
            port = p;
            break;
        }
    const fs::path dir = fs::temp_directory_path() / ("fuzzball_bench_agent_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const std::string P = std::to_string(port);
    std::vector<pid_t> players;
    const pid_t srv = spawn({server, "server::port=" + P, "server::coach_port=" + std::to_string(port + 1),
                             "server::olcoach_port=" + std::to_string(port + 2), "server::synch_mode=true",
                             "server::coach=true", "server::coach_w_referee=true",
                             "server::game_logging=false", "server::text_logging=false"},
                            (dir / "server.out").string());
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    auto start_team = [&](const std::string& team, bool stats) {
        for (int i = 1; i <= 11; ++i) {
            std::vector<std::string> args = {bin + (i == 1 ? "/fuzzball-goalie" : "/fuzzball-player"),
                                             "-h", "127.0.0.1", "-p", P, "-t", team};
            if (stats && !config.empty()) {
                args.push_back("--config");
                args.push_back(config);
            }
            if (stats) {
                args.push_back("--stats-file");
                args.push_back((dir / (team + "_" + std::to_string(i) + ".json")).string());
            }
            players.push_back(spawn(args, (dir / (team + "_" + std::to_string(i) + ".out")).string()));
            std::this_thread::sleep_for(std::chrono::milliseconds(60));
        }
    };
    start_team("Fuzzball", true);
    if (opponent == "baseline") {
        players.push_back(spawn({bin + "/fuzzball-scripted-team", "-h", "127.0.0.1", "-p", P, "-t", "Baseline"},
                                (dir / "baseline.out").string()));
    } else {
        start_team("Fuzzball2", false);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    if (!kickOff(port + 1)) std::cerr << "warning: the trainer could not kick off\n";
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(seconds * 1000)));
    for (pid_t p : players) kill(p, SIGTERM);
    for (pid_t p : players) waitpid(p, nullptr, 0);
    kill(srv, SIGINT);
    waitpid(srv, nullptr, 0);

    std::printf("%-6s %7s %14s %13s %12s %11s %11s %9s\n", "player", "cycles", "cpu/cycle us",
                "cpu p99 us", "decide us", "decide p99", "decide max", "RSS MB");
    double cpu_mean = 0, decide_mean = 0, cpu_p99 = 0, decide_p99 = 0, decide_max = 0, rss = 0;
    int n = 0;
    for (int i = 1; i <= 11; ++i) {
        std::ifstream in(dir / ("Fuzzball_" + std::to_string(i) + ".json"));
        if (!in) continue;
        nlohmann::json j;
        try {
            in >> j;
        } catch (...) {
            continue;
        }
        std::printf("%-6d %7d %14.1f %13.1f %12.1f %11.1f %11.1f %9.1f\n", j["unum"].get<int>(),
                    j["cycles"].get<int>(), j["cycle_cpu_us_mean"].get<double>(),
                    j["cycle_cpu_us_p99"].get<double>(), j["decide_us_mean"].get<double>(),
                    j["decide_us_p99"].get<double>(), j["decide_us_max"].get<double>(),
                    j["peak_rss_kb"].get<double>() / 1024.0);
        cpu_mean += j["cycle_cpu_us_mean"].get<double>();
        decide_mean += j["decide_us_mean"].get<double>();
        cpu_p99 = std::max(cpu_p99, j["cycle_cpu_us_p99"].get<double>());
        decide_p99 = std::max(decide_p99, j["decide_us_p99"].get<double>());
        decide_max = std::max(decide_max, j["decide_us_max"].get<double>());
        rss = std::max(rss, j["peak_rss_kb"].get<double>() / 1024.0);
        ++n;
    }
    if (n == 0) {
        std::cerr << "no player statistics were written (see " << dir << ")\n";
        return 1;
    }
    std::printf("all %d: CPU per cycle mean %.1f us (worst player p99 %.1f us); decide mean %.1f us, "
                "worst p99 %.1f us, max %.1f us; peak RSS %.1f MB\n",
                n, cpu_mean / n, cpu_p99, decide_mean / n, decide_p99, decide_max, rss);
    fs::remove_all(dir);
    return 0;
}
