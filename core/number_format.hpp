// Numbers printed the way rcssserver prints them: C++ iostream defaults, i.e. printf "%g"
// with 6 significant digits ("4.39805e-09", "-0", integers without ".0").
#pragma once

#include <string>

namespace fuzzball::core {

// Appends `value` to `out` in iostream-default (%g, precision 6) form.
void appendNumber(std::string& out, double value);
std::string formatNumber(double value);

}  // namespace fuzzball::core
