// How much a number in a `see` message says about the true value: the inverse of the server's
// quantisation model (reference 2.4/2.5). Every observation becomes an estimate with a
// standard deviation, so the filters can weight near flags more than far ones and the ball's
// coarse 0.1 log step less than the flags' 0.01.
#pragma once

#include "core/params.hpp"

namespace fuzzball::wm {

// A measured scalar: the midpoint of the set of true values that print the observed number,
// and the standard deviation of a uniform distribution over it.
struct Estimate {
    double value = 0.0;
    double sigma = 0.0;
};

enum class ObjectKind { Landmark, Movable };  // flags/goals/lines vs. ball/players

class ObservationModel {
public:
    explicit ObservationModel(const core::ServerParams& sp = {}) { setParams(sp); }
    void setParams(const core::ServerParams& sp);
    // After `(ok gaussian_see)` distances are Normal(d, d*rate + f*focus_rate), not quantised.
    void setGaussian(bool on) { gaussian_ = on; }
    bool gaussian() const { return gaussian_; }

    // True distance from a printed DIST. `focus_dist` is the object's distance to the focus
    // point; a negative value means the focus point is the observer (the default).
    Estimate distance(double observed, ObjectKind kind, double focus_dist = -1.0) const;
    // Printed directions are rint(degrees): uniform rounding error of one degree.
    double directionSigmaRad() const { return dir_sigma_rad_; }

    // Radial speed (m/cycle) from DCHG of an object whose distance is estimated `dist`.
    Estimate distChange(double dchg, double observed_dist, double dist) const;
    // Tangential speed (m/cycle, positive counter-clockwise) from DIRCHG (degrees/cycle).
    Estimate tangentialSpeed(double dirchg_deg, double dist) const;

private:
    Estimate logQuantInverse(double observed, double log_step) const;

    double step_movable_ = 0.1;
    double step_landmark_ = 0.01;
    double dir_sigma_rad_ = 0.0;
    bool gaussian_ = false;
};

}  // namespace fuzzball::wm
