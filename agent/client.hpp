// The client runtime of one player process: Boost.Asio UDP connection (init handshake,
// then the server's per-client port), the cycle loop and the exits.
//   synch mode   (think) -> decide -> commands + (done)
//   real time    a sense_body opens the cycle; decide when that cycle's see arrives or
//                see_wait_ms after the sense_body, whichever comes first, so the commands
//                reach the server well inside the 100 ms cycle; once per cycle.
// (error ...) / (warning ...) replies are logged and never fatal. Silence longer than
// silence_timeout_s ends the client with a clear message; SIGINT / SIGTERM end it cleanly.
// Every exit path calls Brain::shutdown first (the learning layer saves there).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/brain.hpp"
#include "core/messages/replies.hpp"

namespace fuzzball::agent {

struct ClientOptions {
    std::string host = "127.0.0.1";
    int port = 6000;
    std::string team = "Fuzzball";
    int version = 19;
    bool goalie = false;
    double silence_timeout_s = 10.0;
    double init_timeout_s = 2.0;  // per attempt
    int init_attempts = 3;
    int see_wait_ms = 30;         // real-time mode: longest wait for the cycle's see
    std::string ready_file;       // written once the init reply arrived (for start.sh)
};

// Per-cycle costs, measured by the runtime for the benchmark.
struct ClientStats {
    int cycles = 0;                       // decisions made
    std::vector<uint32_t> decide_ns;      // CPU time of Brain::decide, per cycle
    std::vector<uint32_t> cycle_cpu_ns;   // process CPU time between consecutive decisions
    int errors = 0;                       // (error ...) replies
    int warnings = 0;                     // (warning ...) replies
    int unparsable = 0;
    long peak_rss_kb = 0;
    double total_cpu_s = 0.0;
};

enum class ClientExit {
    Finished = 0,     // time over or signal
    NoServer = 1,     // init not answered or refused
    ServerSilent = 2, // the server went quiet
    SetupFailed = 3,  // the brain could not be built (e.g. a bad vector file): nothing played
};

// Builds the brain once the init reply has told side and unum; nullptr (after saying why)
// ends the client with SetupFailed.
using BrainFactory = std::function<std::unique_ptr<Brain>(const core::msg::InitReply&)>;

// Connects, plays until the game is over (or a signal / silence), then calls shutdown on the
// brain. `stats` (optional) receives the measurements.
ClientExit runClient(const ClientOptions& options, const BrainFactory& factory,
                     ClientStats* stats = nullptr);

// "(init TEAM (version V) [(goalie)])".
std::string initCommand(const ClientOptions& options);

}  // namespace fuzzball::agent
