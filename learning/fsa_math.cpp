// Arithmetic of the FSA learners; tight loops the compiler can vectorise.
#include "learning/fsa_math.hpp"

#include <algorithm>

namespace fuzzball::learning::fsa {

double dot(const double* a, const double* b, std::size_t k) {
    double s = 0.0;
    for (std::size_t i = 0; i < k; ++i) s += a[i] * b[i];
    return s;
}

double dot3(const double* a, const double* b, const double* c, std::size_t k) {
    double s = 0.0;
    for (std::size_t i = 0; i < k; ++i) s += a[i] * b[i] * c[i];
    return s;
}

void qUpdate(double* q, const double* mu, std::size_t k, double alpha, double tdError) {
    const double step = alpha * tdError;
    for (std::size_t i = 0; i < k; ++i) q[i] += step * mu[i];
}

double smallDelta(double policyMass, double delta, std::size_t actions) {
    // With a single candidate there is nothing to shift probability to.
    if (actions < 2) return 0.0;
    return std::min(policyMass, delta / static_cast<double>(actions - 1));
}

double bigDelta(const double* smallDeltas, std::size_t actions, std::size_t chosen,
                std::size_t greedy) {
    if (chosen != greedy) return -smallDeltas[chosen];
    double s = 0.0;
    for (std::size_t a = 0; a < actions; ++a) {
        if (a != chosen) s += smallDeltas[a];
    }
    return s;
}

void policyStep(double* pi, const double* mu, std::size_t k, double bigDeltaSa) {
    const double step = bigDeltaSa / static_cast<double>(k);
    for (std::size_t i = 0; i < k; ++i) pi[i] += step * mu[i];
}

double normalisePolicy(double* pi, const double* muSum, std::size_t k) {
    const double total = dot(pi, muSum, k);
    if (!(total > 0.0)) return total;
    const double inv = 1.0 / total;
    for (std::size_t i = 0; i < k; ++i) pi[i] *= inv;
    return total;
}

void averagePolicyStep(double* pibar, const double* pi, std::size_t k, double count) {
    const double inv = 1.0 / count;
    for (std::size_t i = 0; i < k; ++i) pibar[i] += (pi[i] - pibar[i]) * inv;
}

}  // namespace fuzzball::learning::fsa
