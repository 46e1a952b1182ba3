// The update equations of FSA Q-learning and PHC (thesis 2.4-2.6, 3.1-3.13) as small
// free functions over raw K-length vectors, so each one can be tested against
// hand-computed values and the learners stay free of duplicated arithmetic.
#pragma once

#include <cstddef>

namespace fuzzball::learning::fsa {

// sum_k a(k) b(k)
double dot(const double* a, const double* b, std::size_t k);

// sum_k a(k) b(k) c(k)
double dot3(const double* a, const double* b, const double* c, std::size_t k);

// Q(s,a) = sum_k q(k) mu_k(s,a)                                       (2.5)
inline double qValue(const double* q, const double* mu, std::size_t k) { return dot(q, mu, k); }

// Pi(s,a) = sum_k pi(k) q(k) mu_k(s,a)                                 (3.1)
inline double piValue(const double* pi, const double* q, const double* mu, std::size_t k) {
    return dot3(pi, q, mu, k);
}

// delta_t = r + gamma max_a' Q(s',a') - Q(s,a)                        (2.4)
inline double tdError(double reward, double gamma, double maxNextQ, double qsa) {
    return reward + gamma * maxNextQ - qsa;
}

// q(k) <- q(k) + alpha delta_t mu_k(s,a)                               (2.6)
void qUpdate(double* q, const double* mu, std::size_t k, double alpha, double tdError);

// delta_sa = min(sum_k pi(k) mu_k(s,a), delta / (|A| - 1))            (3.6)
// policyMass is sum_k pi(k) mu_k(s,a).
double smallDelta(double policyMass, double delta, std::size_t actions);

// Delta_sa (3.5): -delta_sa(chosen) unless chosen is the greedy action, then the
// sum of delta_sa' over the other candidates. smallDeltas has `actions` entries.
double bigDelta(const double* smallDeltas, std::size_t actions, std::size_t chosen,
                std::size_t greedy);

// pi(k) <- pi(k) + (Delta_sa / K) mu_k(s,a)                            (3.4)
void policyStep(double* pi, const double* mu, std::size_t k, double bigDeltaSa);

// Linear rescale so that sum_a sum_k pi(k) mu_k(s,a) = 1 over the candidates (3.3).
// The thesis calls this a Boltzmann step, but only this division reproduces its
// worked example. muSum(k) = sum_a mu_k(s,a). Returns the divisor; does nothing and
// returns it when it is not positive.
double normalisePolicy(double* pi, const double* muSum, std::size_t k);

// pibar(k) <- pibar(k) + (pi(k) - pibar(k)) / C                        (3.9)
void averagePolicyStep(double* pibar, const double* pi, std::size_t k, double count);

// PD-WoLF slopes of one action after its step, d = sum_k (Delta_sa / K) mu_k(s,a)
// (3.12), each fuzzy state taking d by its membership (see PdWolfLearner):
//   slope2(k) += mu_k ((d - slope(k)) - slope2(k));  slope(k) += mu_k (d - slope(k))
void slopeStep(double* slope, double* slope2, const double* mu, std::size_t k, double d);

}  // namespace fuzzball::learning::fsa
