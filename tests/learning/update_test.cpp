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
    // (3.6): min(policy mass, delta / (|A| - 1))
    EXPECT_DOUBLE_EQ(fsa::smallDelta(0.4867, 0.5, 2), 0.4867);
    EXPECT_DOUBLE_EQ(fsa::smallDelta(0.4867, 0.5, 3), 0.25);
    EXPECT_DOUBLE_EQ(fsa::smallDelta(0.1, 0.8, 5), 0.1);
    EXPECT_DOUBLE_EQ(fsa::smallDelta(0.9, 0.8, 1), 0.0);  // nothing to move to
    // (3.5): -delta_sa(chosen) unless chosen is greedy, then the others' sum.
    const double d[3] = {0.1, 0.2, 0.3};
    EXPECT_DOUBLE_EQ(fsa::bigDelta(d, 3, 1, 2), -0.2);
    EXPECT_DOUBLE_EQ(fsa::bigDelta(d, 3, 2, 2), 0.3);
    EXPECT_DOUBLE_EQ(fsa::bigDelta(d, 3, 0, 0), 0.5);
}

TEST(FsaMath, PolicyStepNormaliseAndAverage) {
    double pi[2] = {0.52, 0.43};
    const double mu[2] = {0.63, 0.37};
    fsa::policyStep(pi, mu, 2, 0.4561);  // (3.4): pi += Delta/K * mu
    EXPECT_NEAR(pi[0], 0.6637, 5e-5);
    EXPECT_NEAR(pi[1], 0.5144, 5e-5);
    const double muSum[2] = {0.29 + 0.63, 0.71 + 0.37};
    const double total = fsa::normalisePolicy(pi, muSum, 2);  // (3.3), linear rescale
    EXPECT_NEAR(total, 0.6636715 * 0.92 + 0.5143785 * 1.08, 1e-12);
    EXPECT_NEAR(fsa::dot(pi, muSum, 2), 1.0, 1e-12);
    double pibar[2] = {0.2, 0.4};
    const double cur[2] = {0.6, 0.0};
    fsa::averagePolicyStep(pibar, cur, 2, 4.0);  // (3.9): pibar += (pi - pibar) / C
    EXPECT_DOUBLE_EQ(pibar[0], 0.3);
    EXPECT_DOUBLE_EQ(pibar[1], 0.3);
}

// Thesis section 3.1, worked example, through the PHC learner's public interface.
TEST(PhcLearner, ReproducesTheThesisWorkedExample) {
    fl::LearnerParams params;  // alpha 0.1, delta 0.5
    fl::PhcLearner learner(2, 1, 2, params);
    learner.setVectors(temperatureVectors("phc"));
    const auto set = temperatureCandidates();

    double pi[2];
    learner.values(set, pi);
    EXPECT_NEAR(pi[0], 2.36987, 1e-12);  // printed as 2.3699
    EXPECT_NEAR(pi[1], 2.77889, 1e-12);  // printed as 2.7789
    std::mt19937_64 rng(1);
    ASSERT_EQ(learner.choose(set, rng), 1u);  // a2

    // delta_t = 0.85: terminal step (max Q(s') = 0) with r = 0.85 + Q(s,a2).
    const double reward = 0.85 + learner.qValue(set.mu(1));
    learner.update(set, 1, reward, 0.0);
    const auto& v = learner.vectors();
    EXPECT_NEAR(v.q[0], 6.25355, 1e-9);
    // The thesis prints q(L) = 4.72295, which multiplies by 0.27 instead of
    // mu_L(a2) = 0.37; equation (2.6) gives 4.7 + 0.1 * 0.85 * 0.37 = 4.73145.
    EXPECT_NEAR(v.q[1], 4.73145, 1e-9);
    // delta_sa(a1) = min(0.4561, 0.5); a2 is greedy, so Delta_sa = 0.4561; the pi step
    // gives (0.6637, 0.5144) and the linear normalisation (0.5692, 0.4411).
    EXPECT_NEAR(v.pi[0], 0.5692, 1.5e-4);
    EXPECT_NEAR(v.pi[1], 0.4411, 1.5e-4);
    const double total = 0.6636715 * 0.92 + 0.5143785 * 1.08;  // sum_a sum_k pi mu
    EXPECT_NEAR(v.pi[0], 0.6636715 / total, 1e-12);  // 0.569135
    EXPECT_NEAR(v.pi[1], 0.5143785 / total, 1e-12);  // 0.441109
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.5);
    EXPECT_EQ(v.updates, 1);
    EXPECT_DOUBLE_EQ(v.totalReward, reward);
}

TEST(PhcLearner, NonGreedyChoiceLosesProbability) {
    fl::PhcLearner learner(2, 1, 2, {});
    learner.setVectors(temperatureVectors("phc"));
    const auto set = temperatureCandidates();
    // a1 is not argmax Q (Q(a1) = 5.135 < Q(a2) = 5.645), so Delta_sa = -delta_sa(a1)
    // = -0.4561: pi(k) -= 0.4561 / 2 * mu_k(a1), then normalise.
    learner.update(set, 0, learner.qValue(set.mu(0)), 0.0);  // delta_t = 0: q unchanged
    const double h = 0.52 - 0.22805 * 0.29, l = 0.43 - 0.22805 * 0.71;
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
    v.pibar = {0.4, 0.6};  // sum pibar q muSum = 4.328: winning
    learner.setVectors(v);
    learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);  // delta_t = 0
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.2);
    // C = 1 after the first update, so pibar becomes pi (3.9).
    EXPECT_EQ(learner.vectors().pibar, learner.vectors().pi);

    std::swap(v.pi, v.pibar);  // now the average policy does better: losing
    learner.setVectors(v);
    learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.8);

    // With the rate delta_l the step uses min(mass, 0.8): a1's mass.
    auto w = temperatureVectors("wolf");
    w.updates = 1;  // C = 2 at the next update
    learner.setVectors(w);
    learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);  // pi == pibar: not winning
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.8);
    const auto& after = learner.vectors();
    EXPECT_NEAR(after.pi[0], 0.6636715 / (0.6636715 * 0.92 + 0.5143785 * 1.08), 1e-12);  // as the example
    EXPECT_NEAR(after.pibar[0], 0.52 + (after.pi[0] - 0.52) / 2.0, 1e-12);
    EXPECT_NEAR(after.pibar[1], 0.43 + (after.pi[1] - 0.43) / 2.0, 1e-12);
}

TEST(PdWolfLearner, RateFollowsTheSignOfDeltaTimesDelta2) {
    fl::PdWolfLearner learner(2, 1, 2, {});
    learner.setVectors(temperatureVectors("pdwolf"));
    const auto set = temperatureCandidates();
    // Step 1: Delta = Delta2 = 0, product not negative: delta_l. Delta_sa = 0.4561,
    // d = 0.4561 / 2 * (0.63 + 0.37) = 0.22805; Delta2 = d - 0 (3.12).
    learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);
    EXPECT_DOUBLE_EQ(learner.lastRate(), 0.8);
    EXPECT_NEAR(learner.policyChange(1), 0.22805, 1e-12);
    EXPECT_NEAR(learner.policyChangeDelta(1), 0.22805, 1e-12);
    EXPECT_DOUBLE_EQ(learner.policyChange(0), 0.0);

    // Keep choosing the greedy a2: its steps shrink once a1's mass falls, Delta2
    // turns negative and the learner slows to delta_w.
    bool sawWin = false;
    for (int i = 0; i < 20; ++i) {
        const double before = learner.policyChange(1) * learner.policyChangeDelta(1);
        const double massA1 = fsa::dot(learner.vectors().pi.data(), set.mu(0), 2);
        const double d0 = learner.policyChange(1);
        learner.update(set, 1, learner.qValue(set.mu(1)), 0.0);
        const double rate = learner.lastRate();
        EXPECT_DOUBLE_EQ(rate, before < 0.0 ? 0.2 : 0.8) << "step " << i;
        sawWin |= rate == 0.2;
        // Delta_sa = delta_sa(a1) = min(mass(a1), rate); d = Delta_sa / 2 * 1.
        const double d = std::min(massA1, rate) / 2.0;
        EXPECT_NEAR(learner.policyChange(1), d, 1e-12);
        EXPECT_NEAR(learner.policyChangeDelta(1), d - d0, 1e-12);
    }
    EXPECT_TRUE(sawWin);
    learner.reset();
    EXPECT_DOUBLE_EQ(learner.policyChange(1), 0.0);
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
    // mass(a1) = 0.4561, mass(a2) = 0.4867: P(a1) = 0.4561 / 0.9428.
    EXPECT_NEAR(static_cast<double>(a1) / n, 0.4561 / 0.9428, 0.015);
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
