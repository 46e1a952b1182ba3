// Self-localisation from see messages made by fuzzball-server's visual sensor (the server's
// quantisation, reference 2.4, 2.6, linked from server/sensors) for a known pose, and from
// literal message text: the world model's ObservationModel only reads them, so a wrong
// inverse of the quantisation shows up as an error instead of cancelling itself out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <variant>

#include "core/field.hpp"
#include "core/messages/server_message.hpp"
#include "server/sensors/visual_sensor.hpp"
#include "server/world/world.hpp"
#include "worldmodel/self_localizer.hpp"

namespace fuzzball::wm {
namespace {

using core::field::LineId;

// Limits of ServerSeesAllOverThePitch, about 1.5 times what the localiser achieved when they
// were set (504 poses: mean 0.033 m, max 0.130 m, head max 0.23 deg).
constexpr double kMaxPosErrorM = 0.2;
constexpr double kMaxHeadErrorDeg = 0.35;
constexpr double kMeanPosErrorM = 0.05;

core::msg::SeeMessage parseSee(const std::string& text) {
    auto parsed = core::parseServerMessage(text);
    EXPECT_TRUE(parsed) << text;
    if (!parsed) return {};
    const auto* see = std::get_if<core::msg::SeeMessage>(&*parsed);
    EXPECT_TRUE(see) << text;
    return see ? *see : core::msg::SeeMessage{};
}

// The see the server sends a lone player at `pos` (normal view width, focus on itself).
core::msg::SeeMessage serverSee(const Vec2& pos, double body_rad, double neck_rad) {
    const core::ServerParams sp;
    const core::PlayerParams pp;
    server::World w(sp, pp, 1);
    server::Player& me = w.player(server::Side::Left, 1);
    me.enabled = true;
    me.body.pos = pos;
    me.body.body = body_rad;
    me.body.neck = neck_rad;
    server::physics::Rng rng(1);  // only the probabilistic change fields use it
    return parseSee(server::seeMessage(w, me, rng));
}

TEST(worldmodel_SelfLocalizer, ExactSeeGivesPoseWithinQuantisation) {
    const ObservationModel om;
    const SelfLocalizer loc;
    const Vec2 pos(10.3, -5.7);
    const double head = core::deg2rad(33.0);
    const auto see = serverSee(pos, core::deg2rad(13.0), core::deg2rad(20.0));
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
    const auto see = serverSee(pos, head, 0.0);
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
    // At (40, 0) facing the right goal 12.5 m away: rcssserver prints 12.6 for both
    // (exp(quantise(log 12.5, 0.01)) = 12.55, rounded to 0.1).
    const auto see = parseSee("(see 0 ((g r) 12.6 0) ((l r) 12.6 90))");
    ASSERT_EQ(see.landmarks.size(), 1u);
    ASSERT_EQ(see.lines.size(), 1u);
    const PoseEstimate est = loc.localize(see, om, PosePrior{});
    ASSERT_TRUE(est.ok);
    EXPECT_LT((est.pos - Vec2(40.0, 0.0)).norm(), 0.1);
    EXPECT_NEAR(est.head_rad, 0.0, core::deg2rad(0.5));
}

// Poses all over the pitch, every 45 degrees: the server's sees localise within what the
// quantisation allows (flags at up to ~60 m are printed to about 0.5%).
TEST(worldmodel_SelfLocalizer, ServerSeesAllOverThePitch) {
    const ObservationModel om;
    const SelfLocalizer loc;
    double worst_pos = 0, worst_head = 0, sum_pos = 0;
    int poses = 0;
    for (double x = -48.0; x <= 48.0; x += 12.0) {
        for (double y = -30.0; y <= 30.0; y += 10.0) {
            for (int deg = -180; deg < 180; deg += 45) {
                const Vec2 pos(x, y);
                const double head = core::deg2rad(deg);
                const auto see = serverSee(pos, head, 0.0);
                if (see.landmarks.size() < 3) continue;
                const PoseEstimate est = loc.localize(see, om, PosePrior{});
                ASSERT_TRUE(est.ok) << x << " " << y << " " << deg;
                const double e = (est.pos - pos).norm();
                const double h = std::abs(core::rad2deg(core::normalizeAngle(est.head_rad - head)));
                EXPECT_LT(e, kMaxPosErrorM) << x << " " << y << " " << deg;
                EXPECT_LT(h, kMaxHeadErrorDeg) << x << " " << y << " " << deg;
                worst_pos = std::max(worst_pos, e);
                worst_head = std::max(worst_head, h);
                sum_pos += e;
                ++poses;
            }
        }
    }
    std::printf("%d poses: position error mean %.4f max %.4f m, head max %.4f deg\n", poses,
                sum_pos / poses, worst_pos, worst_head);
    EXPECT_GE(poses, 350);
    EXPECT_LT(sum_pos / poses, kMeanPosErrorM);
}

// The distances the server prints for the right goal (a landmark) and for the ball (a
// movable object) straight ahead at d metres: the inverse model's interval contains d.
TEST(worldmodel_ObservationModel, InverseQuantisationContainsTheTruth) {
    const ObservationModel om;
    const core::ServerParams sp;
    const core::PlayerParams pp;
    int checked = 0;
    for (double d = 0.3; d < 120.0; d *= 1.07) {
        server::World w(sp, pp, 1);
        server::Player& me = w.player(server::Side::Left, 1);
        me.enabled = true;
        me.body.pos = Vec2(core::field::kHalfLength - d, 0.0);
        w.ball.pos = me.body.pos + Vec2(d, 0.0);
        server::physics::Rng rng(1);
        const auto see = parseSee(server::seeMessage(w, me, rng));
        const int goal = core::field::landmarkIndex("g r");
        for (const auto& l : see.landmarks) {
            if (l.index != goal || !l.dist_m) continue;
            const Estimate e = om.distance(*l.dist_m, ObjectKind::Landmark);
            // Uniform interval: half-width = sqrt(3) sigma.
            EXPECT_LE(std::abs(e.value - d), std::sqrt(3.0) * e.sigma + 1e-9) << "flag at " << d;
            ++checked;
        }
        if (see.ball && see.ball->dist_m) {
            const Estimate e = om.distance(*see.ball->dist_m, ObjectKind::Movable);
            EXPECT_LE(std::abs(e.value - d), std::sqrt(3.0) * e.sigma + 1e-9) << "ball at " << d;
            ++checked;
        }
    }
    std::printf("%d server distances checked\n", checked);
    EXPECT_GE(checked, 170);  // the ball only up to its max observation length
}

}  // namespace
}  // namespace fuzzball::wm
