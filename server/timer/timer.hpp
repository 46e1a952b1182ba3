// Timers that drive a Simulation (reference section 6): real time (100 ms cycles polled
// every 10 ms), synchronous (think/done with rcssserver's time-outs) and a stepped form for
// in-process tests. All run on the caller's thread; none sleeps while messages are waiting.
#pragma once

#include <atomic>
#include <boost/asio.hpp>
#include <chrono>
#include <vector>

namespace fuzzball::server {

class Simulation;

class Timer {
public:
    virtual ~Timer() = default;
    // Runs until stop() or the timer's own end condition.
    virtual void run() = 0;
    void stop() { stop_ = true; }
    bool stopped() const { return stop_; }

protected:
    std::atomic<bool> stop_{false};
};

// Real-time mode: a step every simulator_step ms, sensors right after it, classic see messages
// on the visual ticks in between (VisualClock).
class RealTimeTimer : public Timer {
public:
    RealTimeTimer(boost::asio::io_context& io, Simulation& sim) : io_(io), sim_(sim) {}
    void run() override;

private:
    std::vector<std::chrono::steady_clock::time_point> tickTimes(
        std::chrono::steady_clock::time_point step_time);

    boost::asio::io_context& io_;
    Simulation& sim_;
};

// Synch mode, before the first step: with players > 0 the timer neither steps nor sends
// anything but a keep-alive (Simulation::sendKeepAlive, every second) until that many players
// are connected (or `limit` has passed), so that what a player is told before kick-off does
// not depend on when it connected; once they are all there, the steps before kick-off run as
// fast as the clients answer (no 50 ms pause per step).
struct StartHold {
    int players = 0;
    std::chrono::milliseconds limit{15000};  // connect_wait's 300 steps of 50 ms
};

// Synch mode: step, sensors, (think), then wait for every (done) or 1250 ms; after 20
// incomplete cycles in a row the server shuts down.
class SynchTimer : public Timer {
public:
    static constexpr std::chrono::milliseconds kMissTimeout{1250};
    static constexpr int kMaxMissed = 20;

    SynchTimer(boost::asio::io_context& io, Simulation& sim, StartHold hold = {})
        : io_(io), sim_(sim), hold_(hold) {}
    void run() override;
    long cycles() const { return cycles_; }
    // StartHold: whether every player it waited for was connected at the first step.
    bool startedFull() const { return started_full_; }

private:
    void waitForPlayers();

    boost::asio::io_context& io_;
    Simulation& sim_;
    StartHold hold_;
    bool started_full_ = false;
    long cycles_ = 0;
};

// In-process: the test calls cycle() and delivers messages itself in between.
class SteppedTimer {
public:
    explicit SteppedTimer(Simulation& sim) : sim_(sim) {}
    // step, sensors, think: the test then answers for its clients.
    void cycle();

private:
    Simulation& sim_;
    bool started_ = false;
};

}  // namespace fuzzball::server
