// Fuzzy labels (membership shapes, saturation, partition of unity) and fuzzy state
// aggregation degrees (mean over variables, K = L^N).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "learning/candidate_set.hpp"
#include "learning/fuzzy_state_space.hpp"
#include "learning/fuzzy_variable.hpp"

namespace fl = fuzzball::learning;

TEST(FuzzyVariable, ThreeLabelsSmallMediumLarge) {
    const fl::FuzzyVariable v("x", 0.0, 10.0, 3);  // centres 0, 5, 10
    EXPECT_DOUBLE_EQ(v.labelCentre(1), 5.0);
    double m[3];
    v.memberships(2.0, m);
    EXPECT_DOUBLE_EQ(m[0], 0.6);
    EXPECT_DOUBLE_EQ(m[1], 0.4);
    EXPECT_DOUBLE_EQ(m[2], 0.0);
    v.memberships(7.5, m);
    EXPECT_DOUBLE_EQ(m[0], 0.0);
    EXPECT_DOUBLE_EQ(m[1], 0.5);
    EXPECT_DOUBLE_EQ(m[2], 0.5);
    v.memberships(5.0, m);
    EXPECT_DOUBLE_EQ(m[1], 1.0);
    EXPECT_DOUBLE_EQ(v.membership(2.0, 0), 0.6);
    EXPECT_DOUBLE_EQ(v.membership(2.0, 2), 0.0);
}

TEST(FuzzyVariable, OuterLabelsSaturateAtAndBeyondTheEnds) {
    for (int labels : {3, 5, 7, 9}) {
        const fl::FuzzyVariable v("x", -4.0, 10.0, labels);
        std::vector<double> m(static_cast<std::size_t>(labels));
        for (double x : {-4.0, -5.0, -1e9, -HUGE_VAL}) {
            v.memberships(x, m.data());
            EXPECT_DOUBLE_EQ(m.front(), 1.0) << labels << " labels, x = " << x;
            EXPECT_DOUBLE_EQ(v.membership(x, 0), 1.0);
        }
        for (double x : {10.0, 11.0, 1e9, HUGE_VAL}) {
            v.memberships(x, m.data());
            EXPECT_DOUBLE_EQ(m.back(), 1.0) << labels << " labels, x = " << x;
            EXPECT_DOUBLE_EQ(v.membership(x, labels - 1), 1.0);
        }
    }
}

TEST(FuzzyVariable, MembershipsSumToOneAndAreTriangular) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-20.0, 120.0);
    for (int labels : {2, 3, 5, 7, 9}) {
        const fl::FuzzyVariable v("x", 0.0, 100.0, labels);
        const double w = 100.0 / (labels - 1);
        std::vector<double> m(static_cast<std::size_t>(labels));
        for (int i = 0; i < 2000; ++i) {
            const double x = u(rng);
            v.memberships(x, m.data());
            EXPECT_NEAR(std::accumulate(m.begin(), m.end(), 0.0), 1.0, 1e-12);
            const double c = std::clamp(x, 0.0, 100.0);
            int nonZero = 0;
            for (int l = 0; l < labels; ++l) {
                // Triangle of half-width w around each centre.
                const double expected = std::max(0.0, 1.0 - std::fabs(c - l * w) / w);
                EXPECT_NEAR(m[static_cast<std::size_t>(l)], expected, 1e-12);
                EXPECT_NEAR(v.membership(x, l), expected, 1e-12);
                nonZero += m[static_cast<std::size_t>(l)] > 0.0;
            }
            EXPECT_LE(nonZero, 2);
        }
    }
}

TEST(FuzzyVariable, RejectsBadDefinitionsAndNaN) {
    EXPECT_THROW(fl::FuzzyVariable("x", 0.0, 1.0, 1), std::invalid_argument);
    EXPECT_THROW(fl::FuzzyVariable("x", 1.0, 1.0, 3), std::invalid_argument);
    EXPECT_THROW(fl::FuzzyVariable("x", 0.0, INFINITY, 3), std::invalid_argument);
    const fl::FuzzyVariable v("x", 0.0, 1.0, 3);
    double m[3];
    EXPECT_THROW(v.memberships(NAN, m), std::invalid_argument);
}

namespace {

fl::FuzzyStateSpace space(int labels, int variables) {
    std::vector<fl::FuzzyVariable> vars;
    for (int i = 0; i < variables; ++i) {
        vars.emplace_back("v" + std::to_string(i), 0.0, 10.0 * (i + 1), labels);
    }
    return fl::FuzzyStateSpace(std::move(vars));
}

}  // namespace

TEST(FuzzyStateSpace, SizeIsLabelsToTheVariables) {
    EXPECT_EQ(space(3, 4).size(), 81u);
    EXPECT_EQ(space(5, 4).size(), 625u);
    EXPECT_EQ(space(3, 3).size(), 27u);
    EXPECT_EQ(space(7, 2).size(), 49u);
    EXPECT_EQ(space(9, 1).size(), 9u);
}

TEST(FuzzyStateSpace, DegreeIsTheMeanOfTheVariablesMemberships) {
    const auto s = space(3, 2);  // v0 over [0,10] (centres 0,5,10), v1 over [0,20] (0,10,20)
    const double crisp[2] = {2.0, 15.0};  // v0: (0.6, 0.4, 0); v1: (0, 0.5, 0.5)
    double mu[9];
    s.membership(crisp, mu);
    // k = l0 + 3 l1
    const double m0[3] = {0.6, 0.4, 0.0};
    const double m1[3] = {0.0, 0.5, 0.5};
    for (int l1 = 0; l1 < 3; ++l1) {
        for (int l0 = 0; l0 < 3; ++l0) {
            const std::size_t k = static_cast<std::size_t>(l0 + 3 * l1);
            EXPECT_NEAR(mu[k], (m0[l0] + m1[l1]) / 2.0, 1e-15) << "k = " << k;
            EXPECT_EQ(s.labelOf(k, 0), l0);
            EXPECT_EQ(s.labelOf(k, 1), l1);
        }
    }
    EXPECT_DOUBLE_EQ(mu[1 + 3 * 1], 0.45);  // (Medium, Medium)
    EXPECT_DOUBLE_EQ(mu[2 + 3 * 0], 0.0);   // (Large, Small)
}

TEST(FuzzyStateSpace, MatchesBruteForceForEveryLabelCount) {
    std::mt19937_64 rng(11);
    for (int labels : {3, 5, 7, 9}) {
        const auto s = space(labels, 4);
        std::vector<double> mu(s.size());
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<double> crisp;
            for (int v = 0; v < 4; ++v) {
                crisp.push_back(std::uniform_real_distribution<double>(-5.0, 45.0)(rng));
            }
            s.membership(crisp, mu.data());
            double total = 0.0;
            for (std::size_t k = 0; k < s.size(); ++k) {
                double mean = 0.0;
                for (int v = 0; v < 4; ++v) mean += s.variable(v).membership(crisp[static_cast<std::size_t>(v)], s.labelOf(k, v));
                mean /= 4.0;
                EXPECT_NEAR(mu[k], mean, 1e-12);
                total += mu[k];
            }
            // Each variable's memberships sum to 1, so sum_k mu_k = K / L (why the
            // initial pi of (3.2) satisfies (3.3)).
            EXPECT_NEAR(total, static_cast<double>(s.size()) / labels, 1e-9);
        }
    }
}

TEST(FuzzyStateSpace, MaxSquaredMembershipSumIsReachedAtLabelCentres) {
    for (int labels : {3, 5}) {
        const auto s = space(labels, 4);
        std::vector<double> mu(s.size());
        const std::vector<double> centres{0.0, 20.0, 30.0, 40.0};  // all at a label centre
        s.membership(centres, mu.data());
        double sq = 0.0;
        for (double m : mu) sq += m * m;
        EXPECT_NEAR(sq, fl::maxSquaredMembershipSum(labels, 4), 1e-9);
    }
    EXPECT_DOUBLE_EQ(fl::maxSquaredMembershipSum(3, 4), 13.5);
    EXPECT_DOUBLE_EQ(fl::maxSquaredMembershipSum(5, 4), 50.0);
}

TEST(FuzzyStateSpace, FillsCandidateRowsAndChecksSizes) {
    const auto s = space(3, 4);
    fl::CandidateSet set(s.size(), 2);
    s.fill(set, 1, std::vector<double>{1.0, 2.0, 3.0, 4.0});
    std::vector<double> mu(s.size());
    s.membership(std::vector<double>{1.0, 2.0, 3.0, 4.0}, mu.data());
    for (std::size_t k = 0; k < s.size(); ++k) EXPECT_EQ(set.mu(1)[k], mu[k]);
    EXPECT_THROW(s.fill(set, 0, std::vector<double>{1.0}), std::invalid_argument);
    fl::CandidateSet wrong(27, 1);
    EXPECT_THROW(s.fill(wrong, 0, std::vector<double>{1.0, 2.0, 3.0, 4.0}), std::invalid_argument);
    std::vector<fl::FuzzyVariable> mixed{fl::FuzzyVariable("a", 0, 1, 3), fl::FuzzyVariable("b", 0, 1, 5)};
    EXPECT_THROW(fl::FuzzyStateSpace{mixed}, std::invalid_argument);
}
