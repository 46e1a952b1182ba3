// Matching and tracking of other players; see player_tracker.hpp.
#include "worldmodel/player_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzball::wm {

namespace {

constexpr double kDecay = 0.4;          // player_decay of the default type (others: unknown)
constexpr double kMoveSigma = 0.3;      // m per cycle: unknown dashes of an unseen player
constexpr double kVelMoveSigma = 0.15;  // same, when the velocity was measured recently
constexpr double kMaxIdentifySigma = 6.0;  // m
constexpr double kMaxGate2 = 64.0;         // m^2

bool compatible(const PlayerState& t, const PlayerObservation& o) {
    if (o.side && t.side && *o.side != *t.side) return false;
    if (o.unum != 0 && t.unum != 0 && o.unum != t.unum) return false;
    return true;
}

}  // namespace

void PlayerTracker::predict(bool moving) {
    for (auto& t : tracks_) {
        ++t.age_cycles;
        if (!moving) continue;
        t.pos += t.vel / 1.0;
        t.vel *= kDecay;
        const double s = t.vel_known && t.age_cycles <= 2 ? kVelMoveSigma : kMoveSigma;
        // Linear, not random-walk growth: an unseen player usually keeps running one way.
        t.pos_sigma_m = std::min(kMaxSigma, t.pos_sigma_m + s);
        if (t.age_cycles > 2) t.vel_known = false;
    }
    tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                                 [](const PlayerState& t) {
                                     return t.unum == 0 && t.age_cycles > kForgetUnnamedCycles;
                                 }),
                  tracks_.end());
}

void PlayerTracker::apply(PlayerState& t, const PlayerObservation& o) {
    const double r = std::max(1e-6, o.obs.pos_cov.trace() / 2.0);
    double p = t.age_cycles >= 1000 ? 1e6 : t.pos_sigma_m * t.pos_sigma_m;
    // An identified player far from its track moved in a way we did not model (a move
    // before kick-off, a long unseen run): start the track afresh.
    if ((o.obs.pos - t.pos).squaredNorm() > 9.0 * (p + r) + 1.0) p = 1e6;
    const double k = p / (p + r);
    t.pos += k * (o.obs.pos - t.pos);
    t.pos_sigma_m = std::sqrt(p * r / (p + r));
    if (o.obs.has_vel) {
        t.vel = o.obs.vel;
        t.vel_known = true;
    } else if (!t.vel_known) {
        t.vel = Vec2::Zero();
    }
    if (o.side) t.side = o.side;
    if (o.unum != 0) t.unum = o.unum;
    if (o.goalie) t.goalie = true;
    if (o.body_rad) t.body_rad = o.body_rad;
    if (o.face_rad) t.face_rad = o.face_rad;
    t.tackling = o.tackling;
    t.kicking = o.kicking;
    t.age_cycles = 0;
}

void PlayerTracker::update(const std::vector<PlayerObservation>& seen, const ViewCone& cone) {
    std::vector<char> track_used(tracks_.size(), 0);
    std::vector<int> assignment(seen.size(), -1);
    // 1. Fully identified observations.
    for (size_t i = 0; i < seen.size(); ++i) {
        const auto& o = seen[i];
        if (!o.side || o.unum == 0) continue;
        if (self_side_ && *o.side == *self_side_ && o.unum == self_unum_) continue;
        for (size_t j = 0; j < tracks_.size(); ++j) {
            const auto& t = tracks_[j];
            if (t.side && *t.side == *o.side && t.unum == o.unum) {
                assignment[i] = static_cast<int>(j);
                track_used[j] = 1;
                break;
            }
        }
    }
    // 2. The rest by gated nearest neighbour, cheapest pairs first.
    struct Pair {
        double cost;
        size_t obs, track;
    };
    std::vector<Pair> pairs;
    for (size_t i = 0; i < seen.size(); ++i) {
        if (assignment[i] >= 0) continue;
        const auto& o = seen[i];
        for (size_t j = 0; j < tracks_.size(); ++j) {
            if (track_used[j] || !compatible(tracks_[j], o)) continue;
            const auto& t = tracks_[j];
            // An identified observation may take over an unnamed track of its side only.
            if (o.unum != 0 && t.unum != 0) continue;
            const double var = t.pos_sigma_m * t.pos_sigma_m + o.obs.pos_cov.trace() / 2.0;
            const double d2 = (o.obs.pos - t.pos).squaredNorm();
            // A vague track must not lend its number to whoever appears near it.
            if (t.unum != 0 && t.pos_sigma_m > kMaxIdentifySigma) continue;
            const double gate = std::min(9.0 * var + 1.0, kMaxGate2);
            if (d2 > gate) continue;
            pairs.push_back({d2 / var, i, j});
        }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
    std::vector<int> merged_into(tracks_.size(), -1);
    for (const auto& pr : pairs) {
        if (track_used[pr.track]) continue;
        if (assignment[pr.obs] >= 0) {
            // Already identified: the unnamed track nearby was this player; drop it.
            if (seen[pr.obs].unum != 0 && tracks_[pr.track].unum == 0) {
                merged_into[pr.track] = assignment[pr.obs];
                track_used[pr.track] = 1;
            }
            continue;
        }
        assignment[pr.obs] = static_cast<int>(pr.track);
        track_used[pr.track] = 1;
    }
    // 3. Apply; new tracks for the unmatched.
    std::vector<char> seen_now(tracks_.size(), 0);
    for (size_t i = 0; i < seen.size(); ++i) {
        const auto& o = seen[i];
        if (o.side && self_side_ && *o.side == *self_side_ && o.unum == self_unum_) continue;
        if (assignment[i] >= 0) {
            apply(tracks_[assignment[i]], o);
            seen_now[assignment[i]] = 1;
        }
    }
    std::vector<PlayerState> fresh;
    for (size_t i = 0; i < seen.size(); ++i) {
        const auto& o = seen[i];
        if (assignment[i] >= 0) continue;
        if (o.side && self_side_ && *o.side == *self_side_ && o.unum == self_unum_) continue;
        PlayerState t;
        apply(t, o);
        t.pos = o.obs.pos;
        t.pos_sigma_m = std::sqrt(o.obs.pos_cov.trace() / 2.0);
        fresh.push_back(t);
    }
    // 4. Tracks inside the view cone that were not seen are not where we thought.
    std::vector<PlayerState> kept;
    kept.reserve(tracks_.size() + fresh.size());
    for (size_t j = 0; j < tracks_.size(); ++j) {
        if (merged_into[j] >= 0) continue;
        PlayerState& t = tracks_[j];
        if (!seen_now[j] && t.age_cycles > 0) {
            const Vec2 rel = t.pos - cone.pos;
            const double dist = rel.norm();
            const double ang = std::abs(core::normalizeAngle(core::angleOf(rel) - cone.head_rad));
            const double margin = std::atan2(2.0 * t.pos_sigma_m, std::max(dist, 0.1)) + core::deg2rad(3.0);
            const bool should_see = (ang + margin < cone.half_angle_rad) ||
                                    dist + 2.0 * t.pos_sigma_m < cone.visible_distance - 0.5;
            if (should_see) {
                if (t.unum == 0) continue;
                t.pos_sigma_m = kMaxSigma;
            }
        }
        kept.push_back(t);
    }
    for (auto& f : fresh) kept.push_back(std::move(f));
    tracks_ = std::move(kept);
    sortTracks();
}

void PlayerTracker::sortTracks() {
    std::stable_sort(tracks_.begin(), tracks_.end(), [](const PlayerState& a, const PlayerState& b) {
        const int ka = a.unum == 0 ? 1 : 0, kb = b.unum == 0 ? 1 : 0;
        if (ka != kb) return ka < kb;
        const int sa = a.side ? static_cast<int>(*a.side) : 0, sb = b.side ? static_cast<int>(*b.side) : 0;
        if (sa != sb) return sa < sb;
        return a.unum < b.unum;
    });
}

PlayerState* PlayerTracker::findMutable(Side side, int unum) {
    for (auto& t : tracks_)
        if (t.side && *t.side == side && t.unum == unum) return &t;
    return nullptr;
}

const PlayerState* PlayerTracker::find(Side side, int unum) const {
    for (const auto& t : tracks_)
        if (t.side && *t.side == side && t.unum == unum) return &t;
    return nullptr;
}

PlayerState& PlayerTracker::findOrAdd(Side side, int unum) {
    if (PlayerState* t = findMutable(side, unum)) return *t;
    PlayerState& t = tracks_.emplace_back();
    t.side = side;
    t.unum = unum;
    return t;
}

void PlayerTracker::setExact(Side side, int unum, bool goalie, int type, const Vec2& pos,
                             const Vec2& vel, double body_rad, double face_rad) {
    PlayerState* t = &findOrAdd(side, unum);
    t->goalie = goalie;
    if (type >= 0) t->type_id = type;
    t->pos = pos;
    t->vel = vel;
    t->vel_known = true;
    t->body_rad = body_rad;
    t->face_rad = face_rad;
    t->pos_sigma_m = 1e-4;
    t->age_cycles = 0;
    sortTracks();
}

void PlayerTracker::hear(Side side, int unum, const Vec2& pos, double sigma) {
    if (const PlayerState* t = find(side, unum); t && t->age_cycles <= 1) return;
    constexpr double kSamePlayerM = 2.0;
    tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                                 [&](const PlayerState& t) {
                                     return t.unum == 0 && (!t.side || *t.side == side) &&
                                            (t.pos - pos).norm() < kSamePlayerM;
                                 }),
                  tracks_.end());
    PlayerState* t = &findOrAdd(side, unum);
    t->pos = pos;
    t->vel = Vec2::Zero();
    t->vel_known = false;
    t->pos_sigma_m = sigma;
    t->age_cycles = 1;
    sortTracks();
}

void PlayerTracker::setType(Side side, int unum, int type) {
    if (PlayerState* t = findMutable(side, unum)) {
        t->type_id = type;
        return;
    }
    PlayerState t;
    t.side = side;
    t.unum = unum;
    t.type_id = type;
    t.pos_sigma_m = kMaxSigma;
    tracks_.push_back(t);
    sortTracks();
}

void PlayerTracker::markUnseenLost() {
    tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                                 [](const PlayerState& t) { return t.unum == 0 && t.age_cycles > 0; }),
                  tracks_.end());
    for (auto& t : tracks_)
        if (t.age_cycles > 0) t.pos_sigma_m = kMaxSigma;
}

void PlayerTracker::removeUnnamed() {
    tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                                 [](const PlayerState& t) { return t.unum == 0; }),
                  tracks_.end());
}

}  // namespace fuzzball::wm
