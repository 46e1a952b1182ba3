// The synch timer against a player that never answers (think): each cycle waits the full
// miss time-out, misses count only once the game runs, and after more than kMaxMissed
// incomplete cycles in a row the timer ends the run by itself (rcssserver shuts down then).
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <chrono>
#include <thread>

#include "server/simulation.hpp"
#include "server/timer/timer.hpp"
#include "tests/server/recording_outbox.hpp"

namespace fuzzball::server {
namespace {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

SimulationOptions synchOptions() {
    SimulationOptions o;
    o.write_logs = false;
    o.seed = 1;
    o.sp.synch_mode = true;
    return o;
}

TEST(ServerSynchTimer, SilentPlayerEndsTheRunAfterMoreThanTwentyMissedCycles) {
    const SimulationOptions o = synchOptions();
    testing::Recorder out;
    Simulation sim(o, out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init Silent (version 19))"));
    asio::io_context io;
    // Keeps run_one_until waiting for the deadline instead of returning at once (no sockets).
    auto work = asio::make_work_guard(io);
    SynchTimer timer(io, sim);
    // Before kick-off (time 0) a missing (done) is not a miss: a client may still connect.
    // The kick-off is posted to the timer's own thread after a few such cycles.
    long cycles_at_kick_off = -1;
    std::thread kick_off([&] {
        std::this_thread::sleep_for(SynchTimer::kMissTimeout * 3);
        asio::post(io, [&] {
            cycles_at_kick_off = timer.cycles();
            sim.kickOff();
        });
    });
    const auto start = Clock::now();
    timer.run();
    const auto elapsed = Clock::now() - start;
    kick_off.join();
    ASSERT_GE(cycles_at_kick_off, 2) << "cycles at time 0 ended early or counted as misses";
    EXPECT_EQ(timer.cycles() - cycles_at_kick_off, SynchTimer::kMaxMissed + 1);
    EXPECT_EQ(sim.world().time, SynchTimer::kMaxMissed + 1);
    // every cycle, before and after the kick-off, waited the whole time-out for the (done)
    const auto waited = SynchTimer::kMissTimeout * timer.cycles();
    EXPECT_GE(elapsed, waited);
    EXPECT_LT(elapsed, waited + std::chrono::seconds(5));
}

// Answers every (think) to player 1 through the io_context, as the network would, until
// `cycles` thinks were sent; then it stops the timer instead.
class AnsweringOutbox : public Outbox {
public:
    AnsweringOutbox(asio::io_context& io, int cycles) : io_(io), cycles_(cycles) {}
    void attach(Simulation* sim, Timer* timer) {
        sim_ = sim;
        timer_ = timer;
    }
    void send(ClientId client, std::string_view message) override {
        if (client != 1 || message != "(think)" || !sim_) return;
        if (++thinks_ >= cycles_) {
            timer_->stop();
            return;
        }
        asio::post(io_, [this] { sim_->receive(1, std::string("(done)") + '\0'); });
    }

private:
    asio::io_context& io_;
    int cycles_;
    int thinks_ = 0;
    Simulation* sim_ = nullptr;
    Timer* timer_ = nullptr;
};

// A cycle whose (done) arrives ends at once: the time-out is only for missing answers.
TEST(ServerSynchTimer, AnsweredCyclesDoNotWaitForTheTimeOut) {
    const SimulationOptions o = synchOptions();
    asio::io_context io;
    auto work = asio::make_work_guard(io);
    constexpr int kCycles = 30;
    AnsweringOutbox out(io, kCycles);
    Simulation sim(o, out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init Quick (version 19))"));
    sim.kickOff();
    SynchTimer timer(io, sim);
    out.attach(&sim, &timer);
    const auto start = Clock::now();
    timer.run();
    const auto elapsed = Clock::now() - start;
    EXPECT_EQ(timer.cycles(), kCycles);
    EXPECT_EQ(sim.world().time, kCycles);
    EXPECT_LT(elapsed, SynchTimer::kMissTimeout * 2) << "answered cycles waited for the time-out";
}

}  // namespace
}  // namespace fuzzball::server
