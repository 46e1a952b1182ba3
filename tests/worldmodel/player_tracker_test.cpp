// Player tracks: identification, matching of unnamed observations, aging.
#include <gtest/gtest.h>

#include "worldmodel/player_tracker.hpp"

namespace fuzzball::wm {
namespace {

PlayerObservation seenAt(std::optional<Side> side, int unum, const Vec2& p) {
    PlayerObservation o;
    o.side = side;
    o.unum = unum;
    o.obs.pos = p;
    o.obs.pos_cov = Eigen::Matrix2d::Identity() * 0.04;
    return o;
}

ViewCone lookingAway() {
    ViewCone c;
    c.pos = Vec2(-40, 0);
    c.head_rad = core::kPi;  // toward our own goal line: nobody in view
    c.half_angle_rad = core::deg2rad(30);
    return c;
}

TEST(worldmodel_PlayerTracker, UnseenPlayersAge) {
    PlayerTracker t;
    t.setSelf(Side::Left, 5);
    t.update({seenAt(Side::Right, 7, Vec2(10, 3))}, lookingAway());
    const PlayerState* p = t.find(Side::Right, 7);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->age_cycles, 0);
    const double s0 = p->pos_sigma_m;
    for (int i = 0; i < 5; ++i) {
        t.predict(true);
        t.update({}, lookingAway());
    }
    p = t.find(Side::Right, 7);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->age_cycles, 5);
    EXPECT_GT(p->pos_sigma_m, s0 + 0.5);
    EXPECT_LT(p->confidence(), 1.0 / (1.0 + s0));
}

TEST(worldmodel_PlayerTracker, UnnamedObservationKeepsTheNumberOfTheNearTrack) {
    PlayerTracker t;
    t.setSelf(Side::Left, 5);
    t.update({seenAt(Side::Left, 2, Vec2(0, 0)), seenAt(Side::Right, 3, Vec2(20, 5))}, lookingAway());
    t.predict(true);
    // Later, far away: the unum is not shown.
    t.update({seenAt(Side::Left, 0, Vec2(0.4, 0.1)), seenAt(Side::Right, 0, Vec2(20.3, 5.2))}, lookingAway());
    ASSERT_EQ(t.players().size(), 2u);
    EXPECT_EQ(t.find(Side::Left, 2)->age_cycles, 0);
    EXPECT_NEAR(t.find(Side::Right, 3)->pos.x(), 20.2, 0.2);
}

TEST(worldmodel_PlayerTracker, UnnamedTracksAreForgotten) {
    PlayerTracker t;
    t.update({seenAt(Side::Right, 0, Vec2(30, 0))}, lookingAway());
    ASSERT_EQ(t.players().size(), 1u);
    for (int i = 0; i <= PlayerTracker::kForgetUnnamedCycles; ++i) t.predict(true);
    EXPECT_TRUE(t.players().empty());
}

TEST(worldmodel_PlayerTracker, TrackInViewButNotSeenIsLost) {
    PlayerTracker t;
    t.update({seenAt(Side::Right, 9, Vec2(-30, 0))}, lookingAway());
    ViewCone c;
    c.pos = Vec2(-40, 0);
    c.head_rad = 0.0;  // now looking right at where it was
    c.half_angle_rad = core::deg2rad(30);
    t.predict(true);
    t.update({}, c);
    EXPECT_GE(t.find(Side::Right, 9)->pos_sigma_m, PlayerTracker::kMaxSigma);
}

}  // namespace
}  // namespace fuzzball::wm
