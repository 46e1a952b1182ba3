// The client runtime of one player process: Boost.Asio UDP connection (init handshake,
// then the server's per-client port), the cycle loop and the exits.
//   synch mode   (think) -> decide -> commands + (done)
//   real time    a sense_body opens the cycle; decide when that cycle's see arrives or
//                see_wait_ms after the sense_body, whichever comes first, so the commands
//                reach the server well inside the 100 ms cycle; once per cycle.
// The init is sent again, with a growing wait, while no reply comes (a lost datagram).
// (error ...) / (warning ...) replies are logged and never fatal. server_wait_seconds of
// silence end the client with a clear message; SIGINT / SIGTERM end it cleanly, also while
// it is still waiting for the init reply. Every exit path after the init calls
// Brain::shutdown first (the learning layer saves there).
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
    int server_wait_seconds = 5;  // silence before leaving (librcsc's server_wait_seconds)
    // Init retries: the first wait for the reply, doubled after each unanswered attempt up to
    // init_max_wait_ms: 300, 600, 1200, then 2000 ms: 8 attempts = 12.1 s before giving up
    // (at 30 % loss each way all 8 fail with probability 0.51^8 = 0.5 %). While the server
    // already sends this client its messages (it took us; the reply was lost), the init goes
    // again every init_first_wait_ms until those 12.1 s are over: about 40 attempts.
    int init_first_wait_ms = 300;
    int init_max_wait_ms = 2000;
    int init_attempts = 8;
    int see_wait_ms = 30;         // real-time mode: longest wait for the cycle's see
    std::string ready_file;       // written once the init reply arrived (for start.sh)
    // Sent right after the init reply, one datagram each (the online coach's "(eye on)").
    std::vector<std::string> after_init;
    // Real-time mode: a see_global opens the cycle (the online coach with eye on gets no
    // sense_body); decide at once.
    bool decide_on_see_global = false;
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
