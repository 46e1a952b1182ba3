// The real-time timer (the server's default mode): a step every simulator_step x
// slow_down_factor ms, never early and never in a burst to catch up after a stall; the
// classic see messages at the visual ticks between two steps. Only lower bounds on the
// times (a loaded machine makes everything later, never earlier), and a median for the
// period itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <boost/asio.hpp>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "server/simulation.hpp"
#include "server/timer/timer.hpp"

namespace fuzzball::server {
namespace {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

SimulationOptions realTimeOptions() {
    SimulationOptions o;
    o.write_logs = false;
    o.seed = 1;
    o.sp.synch_mode = false;
    return o;
}

// Notes when player 1 gets his sense_body (one per step, right after it) and his sees;
// stops the timer after `steps` steps, and stalls once after step `stall_at` (a slow machine).
class TimingOutbox : public Outbox {
public:
    TimingOutbox(int steps, int stall_at, milliseconds stall)
        : steps_(steps), stall_at_(stall_at), stall_(stall) {}
    void attach(Timer* timer) { timer_ = timer; }
    void send(ClientId client, std::string_view message) override {
        if (client != 1) return;
        if (message.rfind("(see ", 0) == 0) sees.push_back(Clock::now());
        if (message.rfind("(sense_body ", 0) != 0) return;
        sense_bodies.push_back(Clock::now());
        const int n = static_cast<int>(sense_bodies.size());
        if (n == stall_at_) std::this_thread::sleep_for(stall_);
        if (n >= steps_ && timer_) timer_->stop();
    }
    std::vector<Clock::time_point> sense_bodies, sees;

private:
    int steps_, stall_at_;
    milliseconds stall_;
    Timer* timer_ = nullptr;
};

milliseconds between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration_cast<milliseconds>(b - a);
}

milliseconds medianSpacing(const std::vector<Clock::time_point>& t, size_t first, size_t last) {
    std::vector<milliseconds> d;
    for (size_t i = first + 1; i <= last; ++i) d.push_back(between(t[i - 1], t[i]));
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
}

TEST(ServerRealTimeTimer, StepsEveryPeriodScaledBySlowDownNeverEarlyNorInABurst) {
    SimulationOptions o = realTimeOptions();
    o.sp.simulator_step = 10;
    o.sp.slow_down_factor = 2;
    const milliseconds period(20);
    const int stall_at = 10;
    const milliseconds stall = 3 * period;
    TimingOutbox out(24, stall_at, stall);
    Simulation sim(o, out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init Clock (version 19))"));
    asio::io_context io;
    auto work = asio::make_work_guard(io);
    RealTimeTimer timer(io, sim);
    out.attach(&timer);
    const auto start = Clock::now();
    timer.run();
    const auto& t = out.sense_bodies;
    ASSERT_EQ(t.size(), 24u);
    EXPECT_EQ(sim.world().steps, 24u);
    // Step k (from 1) comes k periods after the start at the earliest.
    for (size_t k = 0; k < static_cast<size_t>(stall_at); ++k)
        EXPECT_GE(between(start, t[k]), period * static_cast<int>(k + 1) - milliseconds(1)) << "step " << k + 1;
    EXPECT_LE(medianSpacing(t, 0, stall_at - 1), period + period / 2);
    // After the stall the timer starts a new period from now: the two steps after it are
    // each a period apart, not sent at once to catch up.
    const size_t s = static_cast<size_t>(stall_at) - 1;
    EXPECT_GE(between(t[s], t[s + 2]), stall + 2 * period - milliseconds(1));
    EXPECT_LE(medianSpacing(t, s + 2, t.size() - 1), period + period / 2);
}

// A protocol-17 player sees on the classic timing: with the default 100 ms steps and the
// normal high-quality view, a see every fourth visual tick (37.5 ms apart on average, on
// rcssserver's 10 ms clock): 150 ms apart, so they fall between the steps (20 to 90 ms after
// one in three of the four phases, every other one at a step in the fourth). Sent with the
// steps, they would be 100 or 200 ms apart.
TEST(ServerRealTimeTimer, ClassicSeesComeAtTheVisualTicksBetweenSteps) {
    const SimulationOptions o = realTimeOptions();
    TimingOutbox out(10, -1, milliseconds(0));
    Simulation sim(o, out);
    ASSERT_TRUE(sim.connectPlayer(1, "(init Classic (version 17))"));
    asio::io_context io;
    auto work = asio::make_work_guard(io);
    RealTimeTimer timer(io, sim);
    out.attach(&timer);
    timer.run();
    ASSERT_EQ(out.sense_bodies.size(), 10u);
    const auto& see = out.sees;
    // 900 ms between the first and the last step: 6 or 7 sees.
    ASSERT_GE(see.size(), 5u);
    const milliseconds median = medianSpacing(see, 0, see.size() - 1);
    std::printf("%zu sees, %lld ms apart (median)\n", see.size(), static_cast<long long>(median.count()));
    EXPECT_GE(median, milliseconds(140));
    EXPECT_LE(median, milliseconds(160));
    // Sees away from the steps (more than 15 ms after the last sense_body): at least half of
    // them whatever the ticks' phase (sent with the steps there would be none).
    size_t between_steps = 0;
    for (const auto& s : see) {
        auto next = std::upper_bound(out.sense_bodies.begin(), out.sense_bodies.end(), s);
        if (next != out.sense_bodies.begin() && between(*(next - 1), s) > milliseconds(15)) ++between_steps;
    }
    EXPECT_GE(2 * between_steps, see.size() - 1);
}

}  // namespace
}  // namespace fuzzball::server
