// Heterogeneous player types (reference 4.5, rcssserver heteroplayer.cpp): type 0 holds the
// server's parameters, the others are drawn from one std::mt19937 seeded with the seed. The
// draw order and the rejection rules decide every later type, so they follow the server:
// a delta range of zero width consumes no random number, a rejected candidate stops drawing
// at the failed check, and a full candidate must give a reachable top speed.
#include <cmath>
#include <random>
#include <utility>

#include "server/physics/physics.hpp"

namespace fuzzball::server::physics {

namespace {

class DeltaSource {
  public:
    explicit DeltaSource(unsigned int seed) : engine_(seed) {}

    double operator()(double min, double max) {
        if (min == max) return min;
        if (min > max) std::swap(min, max);
        std::uniform_real_distribution<double> dist(min, max);
        return dist(engine_);
    }

  private:
    std::mt19937 engine_;
};

// One candidate; false when a check rejects it (the remaining deltas are then not drawn).
bool drawCandidate(core::PlayerType& t, const core::ServerParams& sp, const core::PlayerParams& pp,
                   DeltaSource& delta) {
    double d = delta(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
    t.player_speed_max = sp.player_speed_max + d;
    if (t.player_speed_max <= 0.0) return false;
    t.stamina_inc_max = sp.stamina_inc_max + d * pp.stamina_inc_max_delta_factor;
    if (t.stamina_inc_max <= 0.0) return false;

    d = delta(pp.player_decay_delta_min, pp.player_decay_delta_max);
    t.player_decay = sp.player_decay + d;
    if (t.player_decay <= 0.0) return false;
    t.inertia_moment = sp.inertia_moment + d * pp.inertia_moment_delta_factor;
    if (t.inertia_moment < 0.0) return false;

    // The old dash_power_rate / player_size trade-off (zero range by default).
    d = delta(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
    t.dash_power_rate = sp.dash_power_rate + d;
    if (t.dash_power_rate <= 0.0) return false;
    t.player_size = sp.player_size + d * pp.player_size_delta_factor;
    if (t.player_size <= 0.0) return false;

    d = delta(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
    t.dash_power_rate = sp.dash_power_rate + d;
    if (t.dash_power_rate <= 0.0) return false;
    t.stamina_inc_max = sp.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;
    if (t.stamina_inc_max <= 0.0) return false;

    d = delta(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
    t.kickable_margin = sp.kickable_margin + d;
    if (t.kickable_margin <= 0.0) return false;
    t.kick_rand = sp.kick_rand + d * pp.kick_rand_delta_factor;
    if (t.kick_rand < 0.0) return false;  // with server::kick_rand=0 half the draws end here

    d = delta(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
    t.extra_stamina = sp.extra_stamina + d;
    if (t.extra_stamina < 0.0) return false;
    t.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
    t.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;
    if (t.effort_max <= 0.0 || t.effort_min <= 0.0) return false;

    d = delta(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
    t.kick_power_rate = sp.kick_power_rate + d;
    t.foul_detect_probability =
        sp.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;

    t.catchable_area_l_stretch =
        delta(pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);

    const double real_speed_max =
        (sp.maxpower * t.dash_power_rate * t.effort_max) / (1.0 - t.player_decay);
    return sp.player_speed_max_min - core::kEps < real_speed_max &&
           real_speed_max < t.player_speed_max + core::kEps;
}

}  // namespace

std::vector<core::PlayerType> generatePlayerTypes(const core::ServerParams& sp,
                                                  const core::PlayerParams& pp, unsigned int seed) {
    constexpr int kMaxTrials = 1000;
    const int count = pp.player_types < 1 ? 1 : pp.player_types;
    std::vector<core::PlayerType> types;
    types.reserve(static_cast<size_t>(count));
    types.push_back(core::defaultPlayerType(sp));

    DeltaSource delta(seed);  // one generator for all types, as the server's static engine
    for (int id = 1; id < count; ++id) {
        const core::PlayerType fallback = [&] {
            core::PlayerType t = core::defaultPlayerType(sp);
            t.id = id;
            return t;
        }();
        core::PlayerType t = fallback;  // observation fields keep their defaults
        bool accepted = false;
        for (int trial = 0; trial < kMaxTrials && !accepted; ++trial) {
            accepted = drawCandidate(t, sp, pp, delta);
        }
        if (!accepted) t = fallback;
        t.id = id;
        types.push_back(t);
    }
    return types;
}

}  // namespace fuzzball::server::physics
