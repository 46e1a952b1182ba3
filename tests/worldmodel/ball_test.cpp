// Ball tracker: prediction with ball_decay, filtering, kick detection.
#include <gtest/gtest.h>

#include "worldmodel/ball_tracker.hpp"

namespace fuzzball::wm {
namespace {

TEST(worldmodel_BallTracker, PredictionAppliesDecay) {
    BallTracker b;
    b.setExact(Vec2(0, 0), Vec2(1, 0));
    // x_n = v (1 - 0.94^n) / (1 - 0.94): 1 + 0.94 + 0.8836 after three cycles.
    EXPECT_NEAR(b.predictPos(3, 0.94).x(), 2.8236, 1e-9);
    EXPECT_NEAR(b.predictVel(3, 0.94).x(), 0.830584, 1e-9);
    core::ServerParams sp;
    b.predict(sp);
    EXPECT_NEAR(b.state().pos.x(), 1.0, 1e-9);
    EXPECT_NEAR(b.state().vel.x(), 0.94, 1e-9);
    EXPECT_EQ(b.state().pos_age_cycles, 1);
}

MovableObservation obsAt(const Vec2& p, double sigma) {
    MovableObservation o;
    o.pos = p;
    o.pos_cov = Eigen::Matrix2d::Identity() * sigma * sigma;
    return o;
}

TEST(worldmodel_BallTracker, SuccessivePositionsGiveVelocity) {
    core::ServerParams sp;
    BallTracker b;
    Vec2 pos(0, 0), vel(1.5, -0.5);
    b.update(obsAt(pos, 0.05));
    for (int i = 0; i < 12; ++i) {
        pos += vel;
        vel *= sp.ball_decay;
        b.predict(sp);
        b.update(obsAt(pos, 0.05));
    }
    EXPECT_LT((b.state().vel - vel).norm(), 0.05);
    EXPECT_LT((b.state().pos - pos).norm(), 0.05);
}

TEST(worldmodel_BallTracker, AJumpResetsTheFilter) {
    core::ServerParams sp;
    BallTracker b;
    b.update(obsAt(Vec2(0, 0), 0.05));
    b.predict(sp);
    b.update(obsAt(Vec2(30, 10), 0.05));  // the trainer moved it
    EXPECT_LT((b.state().pos - Vec2(30, 10)).norm(), 0.1);
}

TEST(worldmodel_BallTracker, MissingBallIsUnknown) {
    BallTracker b;
    b.update(obsAt(Vec2(3, 3), 0.1));
    EXPECT_TRUE(b.state().known);
    b.markMissing();
    EXPECT_FALSE(b.state().known);
}

}  // namespace
}  // namespace fuzzball::wm
