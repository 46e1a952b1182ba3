// Inverse quantisation model; see observation_model.hpp.
#include "worldmodel/observation_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace fuzzball::wm {

namespace {
const double kSqrt12 = std::sqrt(12.0);
constexpr double kPrintStep = 0.1;  // DIST is printed as Quantize(x, 0.1)
}  // namespace

void ObservationModel::setParams(const core::ServerParams& sp) {
    step_movable_ = sp.quantize_step;
    step_landmark_ = sp.quantize_step_l;
    dir_sigma_rad_ = core::deg2rad(1.0) / kSqrt12;
}

// The true distances printing `observed` are the union of the log cells k whose centre
// exp(k*step) rounds to `observed`: [exp((kmin-.5)step), exp((kmax+.5)step)).
Estimate ObservationModel::logQuantInverse(double observed, double log_step) const {
    const double half = kPrintStep / 2.0;
    if (log_step < core::kEps) return {observed, kPrintStep / kSqrt12};
    const double lo_print = std::max(observed - half, 1e-6);
    const double hi_print = observed + half;
    long kmin = static_cast<long>(std::ceil(std::log(lo_print) / log_step - 1e-9));
    long kmax = static_cast<long>(std::floor(std::log(hi_print) / log_step + 1e-9));
    if (observed <= half) kmin = std::min(kmin, kmax);  // everything below also prints 0
    if (kmin > kmax) {
        // No cell centre prints this value (impossible for real messages): trust it as is.
        const long k = std::lround(std::log(std::max(observed, 1e-6)) / log_step);
        kmin = kmax = k;
    }
    double lo = std::exp((static_cast<double>(kmin) - 0.5) * log_step);
    const double hi = std::exp((static_cast<double>(kmax) + 0.5) * log_step);
    if (observed <= half) lo = 0.0;
    return {(lo + hi) / 2.0, std::max(hi - lo, 1e-4) / kSqrt12};
}

Estimate ObservationModel::distance(double observed, ObjectKind kind, double focus_dist) const {
    const double step = kind == ObjectKind::Landmark ? step_landmark_ : step_movable_;
    if (gaussian_) {
        // Normal(d, d*rate + f*focus_rate), rates 0.0125 (movable) / 0.00125 (landmarks).
        const double rate = kind == ObjectKind::Landmark ? 0.00125 : 0.0125;
        const double f = focus_dist < 0 ? observed : focus_dist;
        return {observed, std::max(observed * rate + f * rate, 1e-3)};
    }
    if (focus_dist < 0) return logQuantInverse(observed, step);
    // observed = d - ((f - q(f)) + (d - q(d)))/2: each log error is at most x*(e^{step/2}-1).
    const double cell = std::exp(step / 2.0) - 1.0;
    const double half_width = 0.05 + 0.5 * (observed * cell + focus_dist * cell);
    return {observed, 2.0 * half_width / kSqrt12};
}

Estimate ObservationModel::distChange(double dchg, double observed_dist, double dist) const {
    // DCHG = DIST * Quantize(raw/d, 0.02): raw/d = DCHG/DIST within +-0.01.
    if (gaussian_) return {dchg, 0.01 / kSqrt12 + 0.0125 * std::abs(dchg)};
    const double ratio = observed_dist > 1e-6 ? dchg / observed_dist : 0.0;
    return {ratio * dist, 0.02 * dist / kSqrt12};
}

Estimate ObservationModel::tangentialSpeed(double dirchg_deg, double dist) const {
    return {core::deg2rad(dirchg_deg) * dist, core::deg2rad(0.1) * dist / kSqrt12};
}

}  // namespace fuzzball::wm
