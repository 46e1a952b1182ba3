// VisualClock; see visual_clock.hpp.
#include "server/timer/visual_clock.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fuzzball::server {

namespace {

constexpr int kTimeDelta = 10;  // rcssserver's TIMEDELTA (ms)

// rcssserver's lcm_step without the receive and coach steps, which do not move the ticks.
int periodOf(const core::ServerParams& sp) {
    int lcm = std::max(1, sp.simulator_step);
    lcm = std::lcm(lcm, std::max(1, sp.send_step));
    lcm = std::lcm(lcm, std::max(1, sp.sense_body_step));
    lcm = std::lcm(lcm, std::max(1, sp.synch_see_offset));
    if (sp.synch_mode) lcm = std::lcm(lcm, std::max(1, sp.synch_offset));
    return lcm;
}

}  // namespace

VisualClock::VisualClock(const core::ServerParams& sp) {
    const int sim = std::max(1, sp.simulator_step);
    const int period = periodOf(sp);
    const int steps = std::max(1, period / sim);
    const double quarter = sp.send_step * 0.25;
    const int ticks_per_period = static_cast<int>(std::lround(period / quarter));
    ticks_.assign(steps, {});
    // The loop of rcssserver's timers: a step when the clock passes a multiple of the step,
    // a tick when it passes the next quarter send_step (the counter re-synchronised to the
    // clock each time); step k of the period is the one at k * sim (the last at the period's
    // end is step 0 of the next).
    int c_sent = 1;
    for (int t = kTimeDelta; t <= period; t += kTimeDelta) {
        if (t < quarter * c_sent) continue;
        c_sent = static_cast<int>(std::floor(t / quarter));
        c_sent = c_sent >= ticks_per_period ? 1 : c_sent + 1;
        const int k = (t / sim) % steps;
        ticks_[k].push_back(t - (t / sim) * sim);
    }
    for (auto& v : ticks_) std::sort(v.begin(), v.end());
}

const std::vector<int>& VisualClock::ticksAfter(long step) const {
    const long n = stepsPerPeriod();
    return ticks_[static_cast<size_t>(((step + offset_) % n + n) % n)];
}

void VisualClock::pin(long step, int position) {
    const long n = stepsPerPeriod();
    offset_ = ((position - step) % n + n) % n;
}

}  // namespace fuzzball::server
