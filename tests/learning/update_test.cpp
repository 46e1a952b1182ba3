// The learners' equations against hand-computed values: Q(s,a), the Bellman error,
// the q update, delta_sa, Delta_sa, the pi step and normalisation, the thesis's
// worked example (section 3.1), WoLF / PD-WoLF rate switching, the factory, params.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <numeric>
#include <random>

#include "learning/fsa_math.hpp"
#include "learning/fuzzy_state_space.hpp"
#include "learning/learner_factory.hpp"
#include "learning/phc_learner.hpp"
#include "learning/q_learner.hpp"

namespace fl = fuzzball::learning;
namespace fsa = fuzzball::learning::fsa;

namespace {

// The thesis's temperature agent: fuzzy states High, Low; two actions.
fl::CandidateSet temperatureCandidates() {
    fl::CandidateSet set(2, 2);
    set.mu(0)[0] = 0.29;  // a1: mu_High, mu_Low
    set.mu(0)[1] = 0.71;
    set.mu(1)[0] = 0.63;  // a2
    set.mu(1)[1] = 0.37;
    return set;
}

fl::ActivityVectors temperatureVectors(const std::string& algorithm) {
    fl::ActivityVectors v;
    v.algorithm = algorithm;
    v.labels = 2;  // K = 2^1 = 2
    v.variables = 1;
    v.q = {6.2, 4.7};
    if (fl::algorithmHasPi(algorithm)) v.pi = {0.52, 0.43};
    if (fl::algorithmHasPibar(algorithm)) v.pibar = {0.52, 0.43};
    return v;
}

}  // namespace

TEST(FsaMath, QValueAndPiValue) {
    const double q[2] = {6.2, 4.7}, pi[2] = {0.52, 0.43}, mu[2] = {0.29, 0.71};
    EXPECT_NEAR(fsa::qValue(q, mu, 2), 6.2 * 0.29 + 4.7 * 0.71, 1e-12);   // (2.5) = 5.135
    // (3.1): the thesis prints 2.3699 for the exact 2.36987.
    EXPECT_NEAR(fsa::piValue(pi, q, mu, 2), 0.52 * 6.2 * 0.29 + 0.43 * 4.7 * 0.71, 1e-12);
    EXPECT_NEAR(fsa::piValue(pi, q, mu, 2), 2.3699, 5e-5);
}

TEST(FsaMath, BellmanErrorAndQUpdate) {
    EXPECT_DOUBLE_EQ(fsa::tdError(-2.0, 0.3, 10.0, 4.0), -2.0 + 3.0 - 4.0);  // (2.4)
    double q[3] = {1.0, 2.0, 3.0};
    const double mu[3] = {0.5, 0.25, 0.0};
    fsa::qUpdate(q, mu, 3, 0.1, -3.0);  // (2.6): q += 0.1 * -3 * mu
    EXPECT_DOUBLE_EQ(q[0], 1.0 - 0.15);
    EXPECT_DOUBLE_EQ(q[1], 2.0 - 0.075);
    EXPECT_DOUBLE_EQ(q[2], 3.0);
}

TEST(FsaMath, SmallAndBigDelta) {
    // (3.6): min(policy mass, delta / (|A| - 1)), the mass from the thesis's pi and
    // mu rather than its printed result, so a wrong min or mass fails.
    const double pi[2] = {0.52, 0.43}, muA1[2] = {0.29, 0.71}, muA2[2] = {0.63, 0.37};
    const double massA2 = fsa::dot(pi, muA2, 2);
    EXPECT_NEAR(massA2, 0.4867, 5e-5);                      // printed (0.52)(0.63) + (0.43)(0.37)
    EXPECT_DOUBLE_EQ(fsa::smallDelta(massA2, 0.5, 2), massA2);  // cap 0.5 / 1 does not bind
    EXPECT_DOUBLE_EQ(fsa::smallDelta(massA2, 0.5, 3), 0.5 / 2.0);  // cap 0.25 binds
    EXPECT_DOUBLE_EQ(fsa::smallDelta(massA2, 0.8, 5), 0.8 / 4.0);
    EXPECT_DOUBLE_EQ(fsa::smallDelta(fsa::dot(pi, muA1, 2), 0.9, 2), 0.52 * 0.29 + 0.43 * 0.71);
    EXPECT_DOUBLE_EQ(fsa::smallDelta(0.9, 0.8, 1), 0.0);  // nothing to move to
    // (3.5): -delta_sa(chosen) unless chosen is greedy, then the others' sum.
    const double d[3] = {0.1, 0.2, 0.3};
    EXPECT_DOUBLE_EQ(fsa::bigDelta(d, 3, 1, 2), -0.2);
    EXPECT_DOUBLE_EQ(fsa::bigDelta(d, 3, 2, 2), 0.1 + 0.2);
    EXPECT_DOUBLE_EQ(fsa::bigDelta(d, 3, 0, 0), 0.2 + 0.3);
}

// Thesis section 3.1 step by step: each stage takes the previous stage's computed
// result (never the thesis's printed one) and is checked against the printed value
// to the printed precision.
TEST(FsaMath, ThesisWorkedExampleChain) {
    double pi[2] = {0.52, 0.43};
    const double muA1[2] = {0.29, 0.71}, muA2[2] = {0.63, 0.37};
    const double* mu[2] = {muA1, muA2};
    // delta_sa of both actions with delta 0.5, |A| = 2 (3.6).
    double small[2];
    for (int a = 0; a < 2; ++a) small[a] = fsa::smallDelta(fsa::dot(pi, mu[a], 2), 0.5, 2);
    EXPECT_NEAR(small[1], 0.4867, 5e-5);
    EXPECT_NEAR(small[0], 0.4561, 5e-5);
    // a2 is greedy and chosen: Delta_sa = delta_sa(a1) (3.5).
    const double bigDeltaSa = fsa::bigDelta(small, 2, 1, 1);
    EXPECT_NEAR(bigDeltaSa, 0.4561, 5e-5);
    fsa::policyStep(pi, muA2, 2, bigDeltaSa);  // (3.4): pi += Delta / K * mu
    EXPECT_NEAR(pi[0], 0.6637, 5e-5);
    EXPECT_NEAR(pi[1], 0.5144, 5e-5);
    const double muSum[2] = {0.29 + 0.63, 0.71 + 0.37};
    const double stepped[2] = {pi[0], pi[1]};
    const double total = fsa::normalisePolicy(pi, muSum, 2);  // (3.3), linear rescale
    EXPECT_NEAR(total, stepped[0] * 0.92 + stepped[1] * 1.08, 1e-12);
    EXPECT_NEAR(pi[0], 0.5692, 1.5e-4);  // printed; exact 0.56913
    EXPECT_NEAR(pi[1], 0.4411, 5e-5);
    EXPECT_NEAR(fsa::dot(pi, muSum, 2), 1.0, 1e-12);
}

TEST(FsaMath, AveragePolicyStep) {
    double pibar[2] = {0.2, 0.4};
    const double cur[2] = {0.6, 0.0};
    fsa::averagePolicyStep(pibar, cur, 2, 4.0);  // (3.9): pibar += (pi - pibar) / C
    EXPECT_DOUBLE_EQ(pibar[0], 0.2 + (0.6 - 0.2) / 4.0);
    EXPECT_DOUBLE_EQ(pibar[1], 0.4 + (0.0 - 0.4) / 4.0);
}

TEST(FsaMath, SlopeStepIsEq312WhereMembershipIsOne) {
    // k0 crisp (mu 1): exactly (3.12); k1 half: half-way blends; k2 (mu 0): kept.
    double slope[3] = {0.3, 0.3, 0.3}, slope2[3] = {0.1, 0.1, 0.1};
    const double mu[3] = {1.0, 0.5, 0.0};
    fsa::slopeStep(slope, slope2, mu, 3, 0.2);
    EXPECT_DOUBLE_EQ(slope2[0], 0.2 - 0.3);
    EXPECT_DOUBLE_EQ(slope[0], 0.2);
    EXPECT_DOUBLE_EQ(slope2[1], 0.1 + 0.5 * ((0.2 - 0.3) - 0.1));
    EXPECT_DOUBLE_EQ(slope[1], 0.3 + 0.5 * (0.2 - 0.3));
    EXPECT_DOUBLE_EQ(slope2[2], 0.1);
    EXPECT_DOUBLE_EQ(slope[2], 0.3);
}

// Thesis section 3.1, worked example, through the PHC learner's public interface.
// Every expectation is computed here from the example's inputs (pi, q, mu, alpha,
// delta_t, delta) with plain arithmetic, and also compared with the printed figures.
TEST(PhcLearner, ReproducesTheThesisWorkedExample) {
    fl::LearnerParams params;  // alpha 0.1, delta 0.5
    fl::PhcLearner learner(2, 1, 2, params);
    learner.setVectors(temperatureVectors("phc"));
    const auto set = temperatureCandidates();

    double pi[2];
    learner.values(set, pi);
    EXPECT_NEAR(pi[0], 0.52 * 6.2 * 0.29 + 0.43 * 4.7 * 0.71, 1e-12);
    EXPECT_NEAR(pi[1], 0.52 * 6.2 * 0.63 + 0.43 * 4.7 * 0.37, 1e-12);
    EXPECT_NEAR(pi[0], 2.3699, 5e-5);
    EXPECT_NEAR(pi[1], 2.7789, 5e-5);
    std::mt19937_64 rng(1);
    ASSERT_EQ(learner.choose(set, rng), 1u);  // a2

    // delta_t = 0.85: terminal step (max Q(s') = 0) with r = 0.85 + Q(s,a2).
    const double reward = 0.85 + (6.2 * 0.63 + 4.7 * 0.37);
    learner.update(set, 1, reward, 0.0);
    const auto& v = learner.vectors();
    EXPECT_NEAR(v.q[0], 6.2 + 0.1 * 0.85 * 0.63, 1e-9);
    EXPECT_NEAR(v.q[0], 6.25355, 1e-9);
    // The thesis prints q(L) = 4.72295, which multiplies by 0.27 instead of
    // mu_L(a2) = 0.37; equation (2.6) gives 4.73145.
    EXPECT_NEAR(v.q[1], 4.7 + 0.1 * 0.85 * 0.37, 1e-9);
    // a2 stays greedy (Q 5.6904 > 5.1729), so Delta_sa = delta_sa(a1) =
    // min(mass(a1), 0.5 / (2 - 1)); pi += Delta_sa / 2 * mu(a2); then divide by
    // sum_a sum_k pi mu.
    const double bigDeltaSa = std::min(0.52 * 0.29 + 0.43 * 0.71, 0.5 / (2 - 1));
    const double h = 0.52 + bigDeltaSa / 2.0 * 0.63, l = 0.43 + bigDeltaSa / 2.0 * 0.37;
    const double total = h * (0.29 + 0.63) + l * (0.71 + 0.37);
    EXPECT_NEAR(v.pi[0], h / total, 1e-12);
    EXPECT_NEAR(v.pi[1], l / total, 1e-12);
    EXPECT_NEAR(v.pi[0], 0.5692, 1.5e-4);  // printed
    EXPECT_NEAR(v.pi[1], 0.4411, 5e-5);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.5);
    EXPECT_EQ(v.updates, 1);
    EXPECT_DOUBLE_EQ(v.totalReward, reward);
}

// delta_sa is capped by delta / (|A| - 1) with the domain's |A| (the one that sets the
// initial pi, 3.2), not by the number of candidates a decision happens to offer.
TEST(PhcLearner, StepUsesTheDomainsActionCount) {
    for (std::size_t domainActions : {2u, 3u, 5u}) {
        fl::PhcLearner learner(2, 1, domainActions, {});  // delta 0.5
        auto v = temperatureVectors("phc");
        learner.setVectors(v);
        const auto set = temperatureCandidates();  // 2 of the domain's actions
        learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);  // delta_t = 0
        const double cap = 0.5 / static_cast<double>(domainActions - 1);
        const double bigDeltaSa = std::min(0.52 * 0.29 + 0.43 * 0.71, cap);
        const double h = 0.52 + bigDeltaSa / 2.0 * 0.63, l = 0.43 + bigDeltaSa / 2.0 * 0.37;
        const double total = h * 0.92 + l * 1.08;
        EXPECT_NEAR(learner.vectors().pi[0], h / total, 1e-12) << domainActions << " actions";
        EXPECT_NEAR(learner.vectors().pi[1], l / total, 1e-12) << domainActions << " actions";
    }
}

TEST(PhcLearner, NonGreedyChoiceLosesProbability) {
    fl::PhcLearner learner(2, 1, 2, {});
    learner.setVectors(temperatureVectors("phc"));
    const auto set = temperatureCandidates();
    // a1 is not argmax Q (Q(a1) = 5.135 < Q(a2) = 5.645), so Delta_sa = -delta_sa(a1)
    // = -min(mass(a1), 0.5): pi(k) -= delta_sa(a1) / 2 * mu_k(a1), then normalise.
    learner.update(set, 0, learner.qValue(set.mu(0)), 0.0);  // delta_t = 0: q unchanged
    const double step = std::min(0.52 * 0.29 + 0.43 * 0.71, 0.5) / 2.0;
    const double h = 0.52 - step * 0.29, l = 0.43 - step * 0.71;
    const double total = h * 0.92 + l * 1.08;
    EXPECT_NEAR(learner.vectors().q[0], 6.2, 1e-12);
    EXPECT_NEAR(learner.vectors().pi[0], h / total, 1e-12);
    EXPECT_NEAR(learner.vectors().pi[1], l / total, 1e-12);
}

TEST(QLearner, UpdateMatchesHandComputation) {
    fl::QLearner learner(2, 1, 2, {});
    learner.setVectors(temperatureVectors("q"));
    const auto set = temperatureCandidates();
    double v[2];
    learner.values(set, v);
    EXPECT_NEAR(v[0], 5.135, 1e-12);
    EXPECT_NEAR(v[1], 5.645, 1e-12);
    std::mt19937_64 rng(1);
    EXPECT_EQ(learner.choose(set, rng), 1u);
    // r = 1, max Q(s') = 10, gamma 0.3: delta_t = 1 + 3 - 5.645 = -1.645.
    learner.update(set, 1, 1.0, 10.0);
    EXPECT_NEAR(learner.vectors().q[0], 6.2 - 0.1 * 1.645 * 0.63, 1e-12);
    EXPECT_NEAR(learner.vectors().q[1], 4.7 - 0.1 * 1.645 * 0.37, 1e-12);
    EXPECT_EQ(learner.vectors().updates, 1);
    EXPECT_DOUBLE_EQ(learner.vectors().totalReward, 1.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.0);
    EXPECT_NEAR(learner.maxQ(set), learner.qValue(set.mu(1)), 1e-12);
}

TEST(Learner, InitialValuesSatisfyTheNormalisation) {
    // q = 20, pi = L / (|A| K) (3.2), so that sum_a sum_k pi(k) mu_k(s,a) = 1 (3.3).
    std::vector<fl::FuzzyVariable> vars;
    for (int i = 0; i < 4; ++i) vars.emplace_back("v", 0.0, 1.0, 3);
    const fl::FuzzyStateSpace space(vars);
    auto learner = fl::makeLearner("wolf", 3, 4, 5);
    ASSERT_EQ(learner->stateCount(), 81u);
    for (double x : learner->vectors().q) EXPECT_EQ(x, 20.0);
    for (double x : learner->vectors().pi) EXPECT_DOUBLE_EQ(x, 3.0 / (5.0 * 81.0));
    EXPECT_EQ(learner->vectors().pibar, learner->vectors().pi);
    fl::CandidateSet set(81, 5);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t a = 0; a < 5; ++a) space.fill(set, a, std::vector<double>{u(rng), u(rng), u(rng), u(rng)});
    double mass = 0.0;
    for (std::size_t a = 0; a < 5; ++a) mass += fsa::dot(learner->vectors().pi.data(), set.mu(a), 81);
    EXPECT_NEAR(mass, 1.0, 1e-12);
    // ... and every PHC update keeps it at 1 over the decision's candidates.
    learner->update(set, 2, -3.0, learner->maxQ(set));
    mass = 0.0;
    for (std::size_t a = 0; a < 5; ++a) mass += fsa::dot(learner->vectors().pi.data(), set.mu(a), 81);
    EXPECT_NEAR(mass, 1.0, 1e-12);
    learner->reset();
    for (double x : learner->vectors().q) EXPECT_EQ(x, 20.0);
    EXPECT_EQ(learner->vectors().updates, 0);
}

TEST(WolfLearner, WinsSlowlyLosesFast) {
    fl::LearnerParams params;  // delta_w 0.2, delta_l 0.8
    fl::WolfLearner learner(2, 1, 2, params);
    const auto set = temperatureCandidates();  // muSum = (0.92, 1.08)
    auto v = temperatureVectors("wolf");
    v.q = {10.0, 1.0};
    v.pi = {0.6, 0.4};     // sum pi q muSum = 5.952
    v.pibar = {0.4, 0.6};
    v.updates = 1;         // C = 2: pibar moves to (0.5, 0.5), 5.14: winning
    learner.setVectors(v);
    learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);  // delta_t = 0
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.2);

    std::swap(v.pi, v.pibar);  // pi 4.328 against the same moved pibar 5.14: losing
    learner.setVectors(v);
    learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.8);
}

// Table 2 (and Bowling and Veloso) move pibar toward the current pi before choosing
// delta; moving it after the policy step would compare against a stale average and
// average in the stepped pi instead.
TEST(WolfLearner, AveragePolicyMovesBeforeTheRateIsChosen) {
    const auto set = temperatureCandidates();
    auto v = temperatureVectors("wolf");
    v.q = {10.0, 1.0};
    v.pi = {0.6, 0.4};
    v.pibar = {0.4, 0.6};  // before moving, pi beats pibar: 5.952 > 4.328

    // First loop, C = 1: pibar becomes pi, so pi does not beat it: delta_l.
    fl::WolfLearner first(2, 1, 2, {});
    first.setVectors(v);
    first.update(set, 1, first.qValue(set.mu(1)), 0.0);
    EXPECT_DOUBLE_EQ(first.lastRate(), 0.8);
    EXPECT_EQ(first.vectors().pibar, v.pi);  // the pi from before this step

    // C = 4: pibar = pibar + (pi - pibar) / 4 with the pi before the step.
    v.updates = 3;
    fl::WolfLearner later(2, 1, 2, {});
    later.setVectors(v);
    later.update(set, 1, later.qValue(set.mu(1)), 0.0);
    EXPECT_DOUBLE_EQ(later.lastRate(), 0.2);  // 5.952 > 0.45 * 9.2 + 0.55 * 1.08
    EXPECT_NEAR(later.vectors().pibar[0], 0.4 + (0.6 - 0.4) / 4.0, 1e-15);
    EXPECT_NEAR(later.vectors().pibar[1], 0.6 + (0.4 - 0.6) / 4.0, 1e-15);
    // ... and pi took the delta_w step: Delta_sa = min(mass(a1), 0.2).
    const double step = std::min(0.6 * 0.29 + 0.4 * 0.71, 0.2) / 2.0;
    const double h = 0.6 + step * 0.63, l = 0.4 + step * 0.37;
    EXPECT_NEAR(later.vectors().pi[0], h / (h * 0.92 + l * 1.08), 1e-12);
}

// Temperature example, a2 chosen again and again. The expectations follow the
// documented reading of (3.12) and (3.13) step by step from the learner's state
// before each step.
TEST(PdWolfLearner, RateFollowsTheSignOfDeltaTimesDelta2) {
    fl::PdWolfLearner learner(2, 1, 2, {});
    learner.setVectors(temperatureVectors("pdwolf"));
    const auto set = temperatureCandidates();
    const double mu[2] = {0.63, 0.37};  // a2
    // Step 1: all slopes 0, product not negative: delta_l. Delta_sa =
    // min(mass(a1), 0.8) and d = Delta_sa / 2 * (0.63 + 0.37); each k takes mu_k d.
    learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.8);
    const double d1 = (0.52 * 0.29 + 0.43 * 0.71) / 2.0;
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_NEAR(learner.slope(k, 1), mu[k] * d1, 1e-12);
        EXPECT_NEAR(learner.slope2(k, 1), mu[k] * d1, 1e-12);
        EXPECT_DOUBLE_EQ(learner.slope(k, 0), 0.0);  // a1 was not taken
    }

    // Its steps shrink once a1's mass falls, Delta2 turns negative and the learner
    // slows to delta_w.
    bool sawWin = false;
    for (int i = 0; i < 20; ++i) {
        double s[2], s2[2];
        for (std::size_t k = 0; k < 2; ++k) {
            s[k] = learner.slope(k, 1);
            s2[k] = learner.slope2(k, 1);
        }
        const double atS = s[0] * mu[0] + s[1] * mu[1];     // Delta(s,a2)
        const double atS2 = s2[0] * mu[0] + s2[1] * mu[1];  // Delta^2(s,a2)
        const double massA1 = fsa::dot(learner.vectors().pi.data(), set.mu(0), 2);
        learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);
        const double rate = learner.lastRate();
        EXPECT_DOUBLE_EQ(rate, atS * atS2 < 0.0 ? 0.2 : 0.8) << "step " << i;
        sawWin |= rate == 0.2;
        const double d = std::min(massA1, rate) / 2.0;
        for (std::size_t k = 0; k < 2; ++k) {
            EXPECT_NEAR(learner.slope2(k, 1), s2[k] + mu[k] * ((d - s[k]) - s2[k]), 1e-12);
            EXPECT_NEAR(learner.slope(k, 1), s[k] + mu[k] * (d - s[k]), 1e-12);
        }
    }
    EXPECT_TRUE(sawWin);
    learner.reset();
    EXPECT_DOUBLE_EQ(learner.slope(0, 1), 0.0);
}

namespace {

// Two fuzzy states (K = 2) and two candidates, each wholly in one state.
fl::CandidateSet crispCandidates(std::size_t stateOfA0) {
    fl::CandidateSet set(2, 2);
    set.mu(0)[stateOfA0] = 1.0;
    set.mu(1)[1 - stateOfA0] = 1.0;
    return set;
}

}  // namespace

// With crisp memberships (3.12) and (3.13) hold exactly per fuzzy state, and a step
// in one state leaves the slopes of the others alone.
TEST(PdWolfLearner, SlopesAreKeptPerFuzzyState) {
    fl::PdWolfLearner learner(2, 1, 2, {});
    auto v = learner.vectors();  // pi = 2 / (2 * 2) = 0.5 (3.2)
    v.q = {10.0, 1.0};           // a0 in state 0 is greedy
    learner.setVectors(v);
    const auto inState0 = crispCandidates(0);
    const auto inState1 = crispCandidates(1);

    // Step 1: delta_l; Delta_sa = min(pi(1), 0.8) = 0.5, d = 0.5 / 2; pi -> (0.6, 0.4).
    learner.update(inState0, 0, learner.qValue(inState0.mu(0)), 0.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.8);
    EXPECT_DOUBLE_EQ(learner.slope(0, 0), 0.25);
    EXPECT_DOUBLE_EQ(learner.slope2(0, 0), 0.25);
    // Step 2: 0.25 * 0.25 > 0: delta_l; Delta_sa = 0.4, d = 0.2; pi -> (2/3, 1/3).
    learner.update(inState0, 0, learner.qValue(inState0.mu(0)), 0.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.8);
    EXPECT_DOUBLE_EQ(learner.slope(0, 0), 0.2);
    EXPECT_NEAR(learner.slope2(0, 0), 0.2 - 0.25, 1e-15);
    EXPECT_DOUBLE_EQ(learner.slope(1, 0), 0.0);

    // a0 now in state 1: its slopes there are 0, so delta_l, although its slopes in
    // state 0 (0.2 * -0.05 < 0) would say delta_w.
    auto other = learner;
    other.update(inState1, 0, other.qValue(inState1.mu(0)), 0.0);
    EXPECT_DOUBLE_EQ(other.lastRate(), 0.8);
    EXPECT_DOUBLE_EQ(other.slope(0, 0), 0.2);  // state 0 untouched
    EXPECT_NEAR(other.slope2(0, 0), -0.05, 1e-15);
    // Back in state 0 the slopes there decide: delta_w.
    learner.update(inState0, 0, learner.qValue(inState0.mu(0)), 0.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.2);
}

// The same decisions with the candidate rows in another order (as a teammate list
// may come) give the same learning, because slopes follow the action id.
TEST(PdWolfLearner, SlopesFollowTheActionIdNotTheRow) {
    fl::PdWolfLearner byRow(3, 2, 4, {});
    fl::PdWolfLearner permuted(3, 2, 4, {});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t k = byRow.stateCount();
    for (int step = 0; step < 60; ++step) {
        // Three of the four actions, a random one left out, rows reversed in `rev`.
        const std::size_t missing = static_cast<std::size_t>(step % 4);
        fl::CandidateSet set(k, 3), rev(k, 3);
        for (std::size_t row = 0, a = 0; a < 4; ++a) {
            if (a == missing) continue;
            for (std::size_t i = 0; i < k; ++i) set.mu(row)[i] = u(rng) / 3.0;
            set.setAction(row, a);
            std::copy(set.mu(row), set.mu(row) + k, rev.mu(2 - row));
            rev.setAction(2 - row, a);
            ++row;
        }
        const std::size_t chosen = static_cast<std::size_t>(step * 7 % 3);
        const double reward = u(rng) * 10.0 - 5.0;
        byRow.update(set, chosen, reward, 0.0);
        permuted.update(rev, 2 - chosen, reward, 0.0);
        ASSERT_EQ(permuted.lastRate(), byRow.lastRate()) << "step " << step;
    }
    // Equal up to the rounding of sums taken in another row order.
    const auto near = [](const std::vector<double>& x, const std::vector<double>& y) {
        ASSERT_EQ(x.size(), y.size());
        for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-12) << i;
    };
    near(permuted.vectors().q, byRow.vectors().q);
    near(permuted.vectors().pi, byRow.vectors().pi);
    near(permuted.vectors().slope, byRow.vectors().slope);
    near(permuted.vectors().slope2, byRow.vectors().slope2);
    for (std::size_t a = 0; a < 4; ++a) EXPECT_NE(byRow.slope(0, a), 0.0) << a;
}

TEST(PdWolfLearner, RejectsAnActionIdOutsideTheDomain) {
    fl::PdWolfLearner learner(2, 1, 3, {});
    auto set = temperatureCandidates();
    set.setAction(1, 3);
    try {
        learner.update(set, 0, 1.0, 0.0);
        FAIL() << "no exception";
    } catch (const std::out_of_range& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("candidate 1"), std::string::npos) << what;
        EXPECT_NE(what.find("action id 3"), std::string::npos) << what;
        EXPECT_NE(what.find("|A| = 3"), std::string::npos) << what;
    }
    EXPECT_EQ(learner.vectors().updates, 0);  // nothing learned from the bad set
    set.setAction(1, 2);
    EXPECT_NO_THROW(learner.update(set, 1, 1.0, 0.0));
    EXPECT_NE(learner.slope(0, 2), 0.0);
    EXPECT_THROW(learner.slope(0, 3), std::out_of_range);
    EXPECT_THROW(learner.slope2(2, 0), std::out_of_range);
}

// The slopes are part of the vectors: a learner given another's vectors continues
// exactly as the other does; vectors without slopes (a version-1 file) start at 0.
TEST(PdWolfLearner, SlopesTravelWithTheVectors) {
    fl::PdWolfLearner a(2, 1, 2, {});
    const auto set = temperatureCandidates();
    for (int i = 0; i < 3; ++i) a.update(set, 1, a.qValue(set.mu(1)), 0.0);
    fl::PdWolfLearner b(2, 1, 2, {});
    b.setVectors(a.vectors());
    for (int i = 0; i < 5; ++i) {
        a.update(set, 1, a.qValue(set.mu(1)), 0.0);
        b.update(set, 1, b.qValue(set.mu(1)), 0.0);
        EXPECT_EQ(b.lastRate(), a.lastRate()) << "step " << i;
    }
    EXPECT_EQ(b.vectors(), a.vectors());

    auto old = a.vectors();
    old.actions = 0;
    old.slope.clear();
    old.slope2.clear();
    b.setVectors(old);
    EXPECT_EQ(b.vectors().actions, 2u);
    EXPECT_EQ(b.vectors().slope, std::vector<double>(4, 0.0));
    EXPECT_EQ(b.vectors().slope2, std::vector<double>(4, 0.0));
    EXPECT_EQ(b.vectors().pi, a.vectors().pi);

    auto wrong = a.vectors();
    wrong.actions = 3;
    wrong.slope.resize(6, 0.0);
    wrong.slope2.resize(6, 0.0);
    EXPECT_THROW(b.setVectors(wrong), std::invalid_argument);
    wrong = a.vectors();
    wrong.slope.pop_back();
    EXPECT_THROW(b.setVectors(wrong), std::invalid_argument);
}

TEST(CandidateSet, ActionIdsDefaultToTheRowAndResetOnResize) {
    fl::CandidateSet set(3, 2);
    EXPECT_EQ(set.action(0), 0u);
    EXPECT_EQ(set.action(1), 1u);
    set.setAction(0, 7);
    EXPECT_EQ(set.action(0), 7u);
    fl::CandidateSet other(3, 1);
    set.swap(other);
    EXPECT_EQ(other.action(0), 7u);
    EXPECT_EQ(set.size(), 1u);
    other.resize(3);
    for (std::size_t row = 0; row < 3; ++row) EXPECT_EQ(other.action(row), row);
}

TEST(PhcLearner, SamplingFollowsThePolicyMass) {
    fl::LearnerParams params;
    params.selection = fl::Selection::Sample;
    fl::PhcLearner learner(2, 1, 2, params);
    learner.setVectors(temperatureVectors("phc"));
    const auto set = temperatureCandidates();
    std::mt19937_64 rng(9);
    int a1 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) a1 += learner.choose(set, rng) == 0;
    // P(a1) = mass(a1) / (mass(a1) + mass(a2)), mass(a) = sum_k pi(k) mu_k(s,a).
    const double m1 = 0.52 * 0.29 + 0.43 * 0.71, m2 = 0.52 * 0.63 + 0.43 * 0.37;
    EXPECT_NEAR(static_cast<double>(a1) / n, m1 / (m1 + m2), 0.015);
}

TEST(LearnerFactory, EveryRegisteredNameResolves) {
    for (const auto& name : fl::learnerNames()) {
        auto learner = fl::makeLearner(name, 3, 4, 5);
        ASSERT_NE(learner, nullptr);
        EXPECT_EQ(learner->algorithm(), name);
        EXPECT_EQ(learner->vectors().pi.empty(), name == "q");
        EXPECT_EQ(learner->vectors().pibar.empty(), name != "wolf");
    }
    EXPECT_EQ(fl::learnerNames().size(), 4u);
}

TEST(LearnerFactory, UnknownNameGivesAClearError) {
    try {
        fl::makeLearner("sarsa", 3, 4, 5);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("sarsa"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("pdwolf"), std::string::npos);
    }
}

TEST(Learner, RejectsMismatchedVectorsAndSets) {
    auto learner = fl::makeLearner("phc", 3, 4, 5);
    auto v = learner->vectors();
    v.q.pop_back();
    EXPECT_THROW(learner->setVectors(v), std::invalid_argument);
    auto w = learner->vectors();
    w.algorithm = "wolf";
    EXPECT_THROW(learner->setVectors(w), std::invalid_argument);
    auto x = learner->vectors();
    x.actions = 5;  // slopes are PD-WoLF's only
    x.slope.assign(81 * 5, 0.0);
    x.slope2 = x.slope;
    EXPECT_THROW(learner->setVectors(x), std::invalid_argument);
    fl::CandidateSet wrongK(27, 2);
    EXPECT_THROW(learner->update(wrongK, 0, 0.0, 0.0), std::invalid_argument);
    fl::CandidateSet set(81, 2);
    EXPECT_THROW(learner->update(set, 2, 0.0, 0.0), std::out_of_range);
}

TEST(LearnerParams, DefaultsFileMatchesBuiltInDefaults) {
    const auto p = fl::loadLearnerParams(FUZZBALL_SOURCE_DIR "/config/learning_defaults.yaml");
    const fl::LearnerParams d;
    EXPECT_EQ(p.alpha, d.alpha);
    EXPECT_EQ(p.gamma, d.gamma);
    EXPECT_EQ(p.delta, d.delta);
    EXPECT_EQ(p.deltaWin, d.deltaWin);
    EXPECT_EQ(p.deltaLose, d.deltaLose);
    EXPECT_EQ(p.initialQ, d.initialQ);
    EXPECT_EQ(p.selection, d.selection);
    EXPECT_DOUBLE_EQ(d.alpha, 0.1);
    EXPECT_DOUBLE_EQ(d.gamma, 0.3);
    EXPECT_DOUBLE_EQ(d.delta, 0.5);
    EXPECT_DOUBLE_EQ(d.deltaWin, 0.2);
    EXPECT_DOUBLE_EQ(d.deltaLose, 0.8);
}

TEST(LearnerParams, BadValuesNameTheSourceAndKey) {
    const auto expectError = [](const std::string& yaml, const std::string& key) {
        try {
            fl::learnerParamsFromYaml(YAML::Load(yaml), "test.yaml");
            ADD_FAILURE() << yaml;
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    };
    expectError("{alpha: fast}", "alpha");
    expectError("{alpha: 0}", "alpha");
    expectError("{delta_w: 0.9, delta_l: 0.8}", "delta_l");
    expectError("{selection: boltzmann}", "selection");
    expectError("{alhpa: 0.1}", "alhpa");
    const auto p = fl::learnerParamsFromYaml(YAML::Load("{alpha: 0.03, selection: sample}"), "x");
    EXPECT_DOUBLE_EQ(p.alpha, 0.03);
    EXPECT_EQ(p.selection, fl::Selection::Sample);
}
