// One crisp state variable described by evenly spaced triangular fuzzy labels
// (Small / Medium / Large for 3 labels), as in thesis section 3.4, figure 3.3.
#pragma once

#include <cstddef>
#include <string>

namespace fuzzball::learning {

class FuzzyVariable {
public:
    // Labels are centred at min, min + w, ..., max with w = (max - min) / (labels - 1).
    // Throws std::invalid_argument unless labels >= 2 and min < max (both finite).
    FuzzyVariable(std::string name, double min, double max, int labels);

    const std::string& name() const { return name_; }
    double min() const { return min_; }
    double max() const { return max_; }
    int labels() const { return labels_; }
    double labelCentre(int label) const { return min_ + label * width_; }

    // Membership of x in one label. Values outside [min, max] are clamped, so the
    // outer labels saturate at 1 at and beyond the ends of the range.
    double membership(double x, int label) const;

    // Memberships of x in every label (out must hold labels() values). At most two
    // are non-zero and they always sum to 1.
    void memberships(double x, double* out) const;

private:
    std::string name_;
    double min_;
    double max_;
    int labels_;
    double width_;
    double inv_width_;
};

}  // namespace fuzzball::learning
