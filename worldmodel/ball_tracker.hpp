// Ball tracking: a Kalman filter over global (position, velocity) with the server's motion
// model (pos += vel; vel *= ball_decay; polar noise of ball_rand * speed). Seen positions and,
// when the see has them, dist/dir changes are its measurements; kicks by others show up as
// innovations too large for the model, which first widen the velocity (a kick) and, if that
// still does not explain the measurement, reset the filter (the trainer moved the ball).
#pragma once

#include <Eigen/Core>

#include "core/params.hpp"
#include "worldmodel/seen_object.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

class BallTracker {
public:
    const BallState& state() const { return s_; }
    Eigen::Matrix2d posCov() const { return P_.topLeftCorner<2, 2>(); }

    // One simulation step. `accel` is a known push (our own kick), with its variance.
    void predict(const core::ServerParams& sp, const Vec2& accel = Vec2::Zero(),
                 double accel_var = 0.0);
    // Objects do not move in before_kick_off: only age the estimate.
    void age();
    // `seen`: our own see (a teammate's word refreshes the estimate, not what we saw).
    void update(const MovableObservation& obs, bool seen = true);
    // A measurement of another's: taken when the model explains it without a kick (our own
    // see would have shown a kick), else left out, never a reset. The ages stay: what we saw
    // last cycle is fresher than a word.
    bool fuse(const MovableObservation& obs);
    // The ball should have been in view but was not reported: our estimate is wrong.
    void markMissing();
    void setExact(const Vec2& pos, const Vec2& vel);

    // Position after n more cycles without kicks (pos + vel (1 - decay^n) / (1 - decay)).
    Vec2 predictPos(int n, double decay) const;
    Vec2 predictVel(int n, double decay) const;

private:
    void reset(const MovableObservation& obs);
    template <int M>
    bool correct(const MovableObservation& obs, bool kick_possible = true);
    void publish();

    BallState s_;
    Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
    Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity() * 1e4;
    double decay_ = 0.94;
};

}  // namespace fuzzball::wm
