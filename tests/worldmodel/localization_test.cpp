// Self-localisation from synthetic see messages built with the server's own quantisation
// formulas (reference 2.4, 2.6) from a known pose.
#include <gtest/gtest.h>

#include <cmath>

#include "core/field.hpp"
#include "worldmodel/self_localizer.hpp"

namespace fuzzball::wm {
namespace {

using core::field::LineId;

// A see of every landmark within the view cone, as the server prints it.
core::msg::SeeMessage syntheticSee(const Vec2& pos, double head, double half_view,
                                   const ObservationModel& om) {
    core::msg::SeeMessage see;
    const auto table = core::field::landmarks();
    for (int i = 0; i < core::field::kLandmarkCount; ++i) {
        const Vec2 rel = table[i].pos - pos;
        const double dir = core::normalizeAngle(core::angleOf(rel) - head);
        if (std::abs(dir) >= half_view) continue;
        core::msg::SeenLandmark l;
        l.index = i;
        l.dist_m = om.quantizeDistance(rel.norm(), ObjectKind::Landmark);
        l.dir_deg = std::rint(core::rad2deg(dir));
        see.landmarks.push_back(l);
    }
    return see;
}

TEST(worldmodel_SelfLocalizer, ExactSeeGivesPoseWithinQuantisation) {
    const ObservationModel om;
    const SelfLocalizer loc;
    const Vec2 pos(10.3, -5.7);
    const double head = core::deg2rad(33.0);
    const auto see = syntheticSee(pos, head, core::deg2rad(60.0), om);
    ASSERT_GE(see.landmarks.size(), 5u);
    const PoseEstimate est = loc.localize(see, om, PosePrior{});
    ASSERT_TRUE(est.ok);
    EXPECT_LT((est.pos - pos).norm(), 0.15);
    EXPECT_LT(std::abs(core::normalizeAngle(est.head_rad - head)), core::deg2rad(0.5));
    EXPECT_FALSE(est.prior_used);
}

TEST(worldmodel_SelfLocalizer, PriorIsFusedWhenConsistentAndDroppedWhenNot) {
    const ObservationModel om;
    const SelfLocalizer loc;
    const Vec2 pos(-20.0, 12.0);
    const double head = core::deg2rad(-120.0);
    const auto see = syntheticSee(pos, head, core::deg2rad(60.0), om);
    PosePrior prior;
    prior.has_pos = true;
    prior.pos = pos + Vec2(0.02, -0.01);
    prior.pos_cov = Eigen::Matrix2d::Identity() * 0.01;
    prior.has_head = true;
    prior.head_rad = head;
    prior.head_var = 1e-4;
    const PoseEstimate fused = loc.localize(see, om, prior);
    ASSERT_TRUE(fused.ok);
    EXPECT_TRUE(fused.prior_used);
    EXPECT_LT((fused.pos - pos).norm(), 0.1);

    prior.pos = pos + Vec2(5.0, 0.0);  // a collision we did not model
    const PoseEstimate fresh = loc.localize(see, om, prior);
    ASSERT_TRUE(fresh.ok);
    EXPECT_TRUE(fresh.prior_rejected);
    EXPECT_LT((fresh.pos - pos).norm(), 0.2);
}

TEST(worldmodel_SelfLocalizer, HeadFromLineFollowsTheServersConvention) {
    // Facing the right line squarely: a = 0 -> DIR 90.
    EXPECT_NEAR(headFromLine(LineId::Right, 90.0), 0.0, 1e-12);
    // Head 30 deg: a = 0 - 30 = -30 -> DIR = a + 90 = 60.
    EXPECT_NEAR(headFromLine(LineId::Right, 60.0), core::deg2rad(30.0), 1e-12);
    // Head 100 deg toward the bottom line (normal 90): a = -10 -> DIR 80.
    EXPECT_NEAR(headFromLine(LineId::Bottom, 80.0), core::deg2rad(100.0), 1e-12);
    // Head 80 deg: a = +10 -> DIR = a - 90 = -80.
    EXPECT_NEAR(headFromLine(LineId::Bottom, -80.0), core::deg2rad(80.0), 1e-12);
}

TEST(worldmodel_SelfLocalizer, OneFlagAndALineFixThePose) {
    const ObservationModel om;
    const SelfLocalizer loc;
    const Vec2 pos(40.0, 0.0);
    const double head = 0.0;
    core::msg::SeeMessage see;
    core::msg::SeenLandmark g;
    g.index = core::field::landmarkIndex("g r");
    g.dist_m = om.quantizeDistance(12.5, ObjectKind::Landmark);
    g.dir_deg = 0.0;
    see.landmarks.push_back(g);
    core::msg::SeenLine l;
    l.line = LineId::Right;
    l.dist_m = om.quantizeDistance(12.5, ObjectKind::Landmark);
    l.dir_deg = 90.0;
    see.lines.push_back(l);
    const PoseEstimate est = loc.localize(see, om, PosePrior{});
    ASSERT_TRUE(est.ok);
    EXPECT_LT((est.pos - pos).norm(), 0.1);
    EXPECT_NEAR(est.head_rad, head, core::deg2rad(0.5));
}

TEST(worldmodel_ObservationModel, InverseQuantisationContainsTheTruth) {
    const ObservationModel om;
    for (double d = 0.3; d < 120.0; d *= 1.07) {
        for (ObjectKind k : {ObjectKind::Landmark, ObjectKind::Movable}) {
            const Estimate e = om.distance(om.quantizeDistance(d, k), k);
            // Uniform interval: half-width = sqrt(3) sigma.
            EXPECT_LE(std::abs(e.value - d), std::sqrt(3.0) * e.sigma + 1e-9) << d;
        }
    }
}

}  // namespace
}  // namespace fuzzball::wm
