// Arithmetic of the FSA learners; tight loops the compiler can vectorise.
#include "learning/fsa_math.hpp"

#include <algorithm>

namespace fuzzball::learning::fsa {

// Four partial sums: independent chains the compiler can keep in SIMD registers
// (a single running sum cannot be reordered without -ffast-math). The summation
// order is fixed, so results stay deterministic.
double dot(const double* a, const double* b, std::size_t k) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t i = 0;
    for (; i + 4 <= k; i += 4) {
        s0 += a[i] * b[i];
        s1 += a[i + 1] * b[i + 1];
        s2 += a[i + 2] * b[i + 2];
        s3 += a[i + 3] * b[i + 3];
    }
    for (; i < k; ++i) s0 += a[i] * b[i];
    return (s0 + s1) + (s2 + s3);
}

double dot3(const double* a, const double* b, const double* c, std::size_t k) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t i = 0;
    for (; i + 4 <= k; i += 4) {
        s0 += a[i] * b[i] * c[i];
        s1 += a[i + 1] * b[i + 1] * c[i + 1];
        s2 += a[i + 2] * b[i + 2] * c[i + 2];
        s3 += a[i + 3] * b[i + 3] * c[i + 3];
    }
    for (; i < k; ++i) s0 += a[i] * b[i] * c[i];
    return (s0 + s1) + (s2 + s3);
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

void slopeStep(double* slope, double* slope2, const double* mu, std::size_t k, double d) {
    for (std::size_t i = 0; i < k; ++i) {
        const double change2 = d - slope[i];
        slope2[i] += mu[i] * (change2 - slope2[i]);
        slope[i] += mu[i] * change2;
    }
}

}  // namespace fuzzball::learning::fsa
