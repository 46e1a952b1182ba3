// rcssserver's rcss::bound(low, value, high) = min(max(low, value), high): unlike std::clamp
// it maps NaN to `low`, so a bad argument can never reach the state as NaN.
#pragma once

#include <algorithm>

namespace fuzzball::server::physics {

inline double bound(double low, double value, double high) {
    return std::min(std::max(low, value), high);
}

}  // namespace fuzzball::server::physics
