// %g formatting without iostreams: snprintf is several times faster on the server's hot path.
#include "core/number_format.hpp"

#include <cstdio>

namespace fuzzball::core {

void appendNumber(std::string& out, double value) {
    char buf[32];
    const int n = std::snprintf(buf, sizeof buf, "%g", value);
    out.append(buf, n > 0 ? static_cast<size_t>(n) : 0);
}

std::string formatNumber(double value) {
    std::string s;
    appendNumber(s, value);
    return s;
}

}  // namespace fuzzball::core
