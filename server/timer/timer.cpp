// Timers; see timer.hpp.
#include "server/timer/timer.hpp"

#include <spdlog/spdlog.h>

#include "server/simulation.hpp"

namespace fuzzball::server {

using Clock = std::chrono::steady_clock;

// The classic visual ticks of the step just made, as wall-clock times (a tick at 0 ms goes
// out at once, after the sensors).
std::vector<Clock::time_point> RealTimeTimer::tickTimes(Clock::time_point step_time) {
    std::vector<Clock::time_point> out;
    const double slow = sim_.world().sp.slow_down_factor;
    for (int ms : sim_.visualTicks()) {
        if (ms == 0) sim_.sendVisualTick();
        else out.push_back(step_time + std::chrono::milliseconds(static_cast<int>(ms * slow)));
    }
    return out;
}

void RealTimeTimer::run() {
    const auto period = std::chrono::milliseconds(
        std::max(1, static_cast<int>(sim_.world().sp.simulator_step * sim_.world().sp.slow_down_factor)));
    auto next = Clock::now() + period;
    std::vector<Clock::time_point> ticks;
    size_t tick = 0;
    while (!stop_) {
        const bool tick_first = tick < ticks.size() && ticks[tick] < next;
        const auto until = tick_first ? ticks[tick] : next;
        io_.restart();
        while (!stop_ && Clock::now() < until) io_.run_one_until(until);
        if (stop_) break;
        if (tick_first) {
            sim_.sendVisualTick();
            ++tick;
            continue;
        }
        const auto step_time = Clock::now();
        sim_.step();
        if (sim_.gameOver()) break;
        sim_.sendSensors();
        ticks = tickTimes(step_time);
        tick = 0;
        next += period;
        if (next < Clock::now()) next = Clock::now() + period;  // never try to catch up in bursts
    }
}

void SynchTimer::waitForPlayers() {
    auto logger = spdlog::get("server");
    const auto begin = Clock::now();
    const auto until = begin + hold_.limit;
    auto keep_alive = begin + std::chrono::seconds(1);
    while (!stop_ && sim_.connectedPlayers() < hold_.players && Clock::now() < until) {
        io_.restart();
        io_.run_one_until(std::min(until, keep_alive));
        if (Clock::now() >= keep_alive) {
            sim_.sendKeepAlive();
            keep_alive += std::chrono::seconds(1);
        }
    }
    started_full_ = sim_.connectedPlayers() >= hold_.players;
    const long ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - begin).count();
    if (!logger) return;
    if (started_full_)
        logger->info("{} players connected after {} ms: the game starts", sim_.connectedPlayers(), ms);
    else if (!stop_)
        logger->warn("only {} of {} players connected within {} ms: stepping without them (what "
                     "happens before kick-off now depends on when the others connect)",
                     sim_.connectedPlayers(), hold_.players, ms);
}

void SynchTimer::run() {
    int missed = 0;
    auto logger = spdlog::get("server");
    if (hold_.players > 0) waitForPlayers();
    while (!stop_) {
        sim_.step();
        if (sim_.gameOver()) break;
        sim_.sendSensors();
        // Classic visual ticks before synch_offset go out before the (think), the others once
        // every (done) is in (rcssserver waits for them inside its think tick).
        const std::vector<int> ticks = sim_.visualTicks();
        const int think_at = sim_.world().sp.synch_offset;
        for (int ms : ticks)
            if (ms < think_at) sim_.sendVisualTick();
        sim_.sendThink();
        ++cycles_;
        const auto start = Clock::now();
        const auto deadline = start + kMissTimeout;
        // At time 0 rcssserver sleeps 50 ms per cycle, so connecting clients get time.
        // With everyone connected by the start hold there is no one to wait for.
        const bool pause = sim_.world().time == 0 && !started_full_;
        const auto min_end = pause ? start + std::chrono::milliseconds(50) : start;
        io_.restart();
        io_.poll();
        while (!stop_ && (!sim_.allDone() || Clock::now() < min_end) && Clock::now() < deadline) {
            io_.run_one_until(sim_.allDone() ? min_end : deadline);
        }
        if (stop_) break;
        sim_.endThinkPhase();
        for (int ms : ticks)
            if (ms >= think_at) sim_.sendVisualTick();
        // As rcssserver: misses count only once the game runs (time > 0; before kick-off a
        // client may still be connecting), and only MORE than kMaxMissed in a row end it.
        if (!sim_.allDone() && sim_.world().time > 0) {
            if (logger) logger->warn("Someone missed a cycle at time {}", sim_.world().time);
            if (++missed > kMaxMissed) {
                if (logger) logger->warn("{} incomplete cycles in a row: shutting down", missed);
                break;
            }
        } else {
            if (!sim_.allDone() && started_full_ && logger)
                logger->warn("Someone missed a cycle before kick-off (step {})", sim_.world().steps);
            missed = 0;
        }
    }
}

void SteppedTimer::cycle() {
    // the ticks after the last think phase come first (see SynchTimer::run)
    const int think_at = sim_.world().sp.synch_offset;
    if (started_) {
        sim_.endThinkPhase();
        for (int ms : sim_.visualTicks())
            if (ms >= think_at) sim_.sendVisualTick();
    }
    started_ = true;
    sim_.step();
    sim_.sendSensors();
    for (int ms : sim_.visualTicks())
        if (ms < think_at) sim_.sendVisualTick();
    sim_.sendThink();
}

}  // namespace fuzzball::server
