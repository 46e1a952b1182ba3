// Tracks of the other players. A see's players are matched to the tracks: by side and unum
// when the see shows the unum, otherwise (unum hidden beyond unum_far_length, or a close (P))
// to the nearest compatible track within a gate, identified tracks included, so a teammate
// seen far away keeps its number. Unmatched observations open unnamed tracks; a track that
// should have been in view but was not seen is dropped (unnamed) or marked lost (identified).
// Positions between sees follow the last known velocity with the player decay and a growing
// uncertainty.
#pragma once

#include <optional>
#include <vector>

#include "core/params.hpp"
#include "worldmodel/seen_object.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

struct PlayerObservation {
    std::optional<Side> side;
    int unum = 0;
    bool goalie = false;
    MovableObservation obs;
    std::optional<double> body_rad;  // global
    std::optional<double> face_rad;  // global
    bool tackling = false;
    bool kicking = false;
};

// What the observer could see in this see: for the "should have been seen" test.
struct ViewCone {
    Vec2 pos = Vec2::Zero();
    double head_rad = 0.0;
    double half_angle_rad = 1.0;
    double visible_distance = 3.0;
};

class PlayerTracker {
public:
    void setSelf(Side side, int unum) { self_side_ = side; self_unum_ = unum; }
    void clear() { tracks_.clear(); }

    // One simulation step (moving = false in before_kick_off: only age).
    void predict(bool moving);
    void update(const std::vector<PlayerObservation>& seen, const ViewCone& cone);
    void setExact(Side side, int unum, bool goalie, int type, const Vec2& pos, const Vec2& vel,
                  double body_rad, double face_rad);
    void setType(Side side, int unum, int type);
    // Players may teleport (move in before_kick_off / after a goal): every track not seen in
    // the latest see is lost.
    void markUnseenLost();
    // A teammate's word on a player, `sigma` metres off: taken unless we saw him in the last
    // cycle ourselves (an unnamed track where he is said to be is taken to be him), as one
    // cycle old.
    void hear(Side side, int unum, const Vec2& pos, double sigma);
    // Drops unnamed tracks (fullstate mode lists every player).
    void removeUnnamed();

    // Every track (identified first, then unnamed), newest knowledge; the decision layers
    // filter by age or confidence.
    const std::vector<PlayerState>& players() const { return tracks_; }
    const PlayerState* find(Side side, int unum) const;

    static constexpr int kForgetUnnamedCycles = 30;
    static constexpr double kMaxSigma = 40.0;

private:
    PlayerState* findMutable(Side side, int unum);
    PlayerState& findOrAdd(Side side, int unum);  // a new identified track if none
    void apply(PlayerState& t, const PlayerObservation& o);
    void sortTracks();

    std::vector<PlayerState> tracks_;
    std::optional<Side> self_side_;
    int self_unum_ = 0;
};

}  // namespace fuzzball::wm
