// Stamina, effort, recovery and capacity bookkeeping after the movement (reference 4.4,
// rcssserver Player::updateStamina / recoverAll). The dash cost itself is taken in applyLegs.
#include <algorithm>

#include "server/physics/physics.hpp"

namespace fuzzball::server::physics {

void updateStamina(PlayerBody& p, const core::ServerParams& sp) {
    const double max = sp.stamina_max;
    if (p.stamina <= sp.recover_dec_thr * max) {
        if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
        if (p.recovery < sp.recover_min) p.recovery = sp.recover_min;
    }
    if (p.stamina <= sp.effort_dec_thr * max) {
        if (p.effort > p.type->effort_min) p.effort -= sp.effort_dec;
        if (p.effort < p.type->effort_min) p.effort = p.type->effort_min;
    }
    if (p.stamina >= sp.effort_inc_thr * max && p.effort < p.type->effort_max) {
        p.effort = std::min(p.effort + sp.effort_inc, p.type->effort_max);
    }

    double inc = std::min(p.recovery * p.type->stamina_inc_max, max - p.stamina);
    const bool limited = sp.stamina_capacity >= 0.0;  // a negative capacity means unlimited
    if (limited && inc > p.capacity) inc = p.capacity;
    p.stamina = std::min(p.stamina + inc, max);
    if (limited) p.capacity = std::max(0.0, p.capacity - inc);
}

void recoverAll(PlayerBody& p, const core::ServerParams& sp) {
    p.stamina = sp.stamina_max;
    p.recovery = 1.0;
    p.effort = p.type->effort_max;
    p.capacity = sp.stamina_capacity;
}

}  // namespace fuzzball::server::physics
