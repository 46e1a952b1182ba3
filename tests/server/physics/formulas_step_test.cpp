// The simulation step (movement, noise, wind, collisions, goal posts, field margin, stamina)
// against values computed by hand from reference 4.x with the v19 defaults.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

#include "server/physics/physics.hpp"
#include "tests/server/physics/formulas_fixture.hpp"

namespace fuzzball::server::physics {
namespace {

using core::deg2rad;
using core::kPi;
using core::rad2deg;
using testing::Fixture;

// ---- movement ----------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, AccelAndSpeedCaps) {
    Fixture f;
    f.p.accel = Vec2(2.0, 0.0);
    movePlayer(f.p, f.sp, f.rng, nullptr);
    EXPECT_NEAR(f.p.pos.x(), 1.0, 1e-12);  // player_accel_max
    Fixture g;
    g.p.vel = Vec2(1.5, 0.0);
    g.p.accel = Vec2(0.1, 0.0);
    movePlayer(g.p, g.sp, g.rng, nullptr);
    EXPECT_NEAR(g.p.pos.x(), 1.05, 1e-12);  // capped because an acceleration was applied
    Fixture h;
    h.p.vel = Vec2(1.5, 0.0);
    movePlayer(h.p, h.sp, h.rng, nullptr);
    EXPECT_NEAR(h.p.pos.x(), 1.5, 1e-12);  // no acceleration: trainer-given speed kept
    EXPECT_NEAR(h.p.vel.x(), 0.6, 1e-12);
}

TEST(ServerPhysicsFormulas, BallRollsWithDecay) {
    Fixture f;
    f.ball.vel = Vec2(2.0, 0.0);
    for (int i = 0; i < 3; ++i) moveBall(f.ball, f.sp, f.rng);
    EXPECT_NEAR(f.ball.pos.x(), 2.0 * (1 + 0.94 + 0.94 * 0.94), 1e-12);
    EXPECT_NEAR(f.ball.vel.x(), 2.0 * std::pow(0.94, 3), 1e-12);
}

TEST(ServerPhysicsFormulas, MovementNoiseBoundedBySpeed) {
    double max_seen = 0.0;
    for (unsigned seed = 1; seed <= 500; ++seed) {
        Fixture f(true);
        f.rng.seed(seed);
        f.p.vel = Vec2(0.5, 0.0);
        f.p.accel = Vec2(0.3, 0.0);  // noise uses the speed after the acceleration: 0.8
        movePlayer(f.p, f.sp, f.rng, nullptr);
        const double noise = (f.p.pos - Vec2(0.8, 0.0)).norm();
        EXPECT_LE(noise, 0.1 * 0.8 + 1e-12);
        EXPECT_NEAR((f.p.vel / 0.4 - f.p.pos).norm(), 0.0, 1e-12);
        max_seen = std::max(max_seen, noise);

        BallBody b;
        b.vel = Vec2(0.0, 2.0);
        moveBall(b, f.sp, f.rng);
        EXPECT_LE((b.pos - Vec2(0.0, 2.0)).norm(), 0.05 * 2.0 + 1e-12);
    }
    EXPECT_GT(max_seen, 0.9 * 0.08);  // the bound is reached, i.e. noise is really drawn
}

TEST(ServerPhysicsFormulas, SeededGeneratorReproducesEverything) {
    auto run = [](unsigned seed) {
        Fixture f(true);
        f.rng.seed(seed);
        f.type.kick_rand = 0.1;
        f.ball.pos = Vec2(0.5, 0.1);
        for (int i = 0; i < 20; ++i) {
            setDash(f.p, f.sp, 80, 10.0 * i);
            turn(f.p, f.sp, 15, f.rng);
            kick(f.p, f.ball, f.sp, 50, 10, f.rng);
            applyLegs(f.p, f.sp, f.rng);
            movePlayer(f.p, f.sp, f.rng, nullptr);
            moveBall(f.ball, f.sp, f.rng);
        }
        return std::make_pair(f.p.pos, f.ball.pos);
    };
    EXPECT_EQ(run(7), run(7));
    EXPECT_NE(run(7), run(8));
}

TEST(ServerPhysicsFormulas, NoiseOffIgnoresTheSeed) {
    auto run = [](unsigned seed) {
        Fixture f(false);
        f.rng.seed(seed);
        f.ball.pos = Vec2(0.5, 0.1);
        f.p.vel = Vec2(0.3, 0.1);
        turn(f.p, f.sp, 40, f.rng);
        kick(f.p, f.ball, f.sp, 70, -20, f.rng);
        movePlayer(f.p, f.sp, f.rng, nullptr);
        setDash(f.p, f.sp, 100, 30);
        applyLegs(f.p, f.sp, f.rng);
        movePlayer(f.p, f.sp, f.rng, nullptr);
        moveBall(f.ball, f.sp, f.rng);
        return std::make_tuple(f.p.pos, f.p.body, f.ball.pos);
    };
    EXPECT_EQ(run(1), run(2));
}

TEST(ServerPhysicsFormulas, FreezeCommitsAnglesAndStops) {
    PlayerBody p;
    p.vel = Vec2(1, 1);
    p.accel = Vec2(0.5, 0);
    p.body_pending = 1.0;
    p.neck_pending = -0.5;
    freezePlayer(p);
    EXPECT_EQ(p.body, 1.0);
    EXPECT_EQ(p.neck, -0.5);
    EXPECT_EQ(p.vel, Vec2(0, 0));
    EXPECT_EQ(p.accel, Vec2(0, 0));
}

TEST(ServerPhysicsFormulas, WindFromParameters) {
    core::ServerParams sp;
    Rng rng(3);
    EXPECT_EQ(makeWind(sp, rng).rand, 0.0);  // wind_rand 0 by default: disabled
    sp.wind_force = 10;
    sp.wind_dir = 90;
    sp.wind_rand = 0.2;
    const Wind w = makeWind(sp, rng);
    EXPECT_NEAR(w.vector.y(), 10.0, 1e-12);
    EXPECT_NEAR(w.rand, 0.2, 1e-15);
    sp.player_rand = 0;
    core::PlayerType t = core::defaultPlayerType(sp);
    PlayerBody p;
    p.type = &t;
    p.vel = Vec2(1.0, 0.0);
    movePlayer(p, sp, w, rng, nullptr);
    // Per axis |v| * (w + U(-0.2, 0.2)) / (60 * 10000).
    EXPECT_NEAR(p.pos.y(), 10.0 / 600000.0, 0.2 / 600000.0 + 1e-15);
    EXPECT_NEAR(p.pos.x(), 1.0, 0.2 / 600000.0 + 1e-15);
    sp.wind_none = true;
    EXPECT_EQ(makeWind(sp, rng).vector, Vec2(0, 0));
}

// ---- collisions --------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, PlayersSeparatedToTouchDistance) {
    Fixture f;
    core::PlayerType t = f.type;
    PlayerBody a, b;
    a.type = b.type = &t;
    a.pos = Vec2(0, 0);
    b.pos = Vec2(0.4, 0);
    a.vel = Vec2(1, 0);
    b.vel = Vec2(-1, 0);
    f.ball.pos = Vec2(20, 20);
    std::vector<PlayerBody*> ps{&a, &b};
    std::vector<CollisionFlags> flags;
    std::vector<int> touched;
    resolveCollisions(ps, f.ball, f.sp, true, nullptr, f.rng, &flags, &touched);
    EXPECT_NEAR(a.pos.x(), 0.2 - 0.3, 1e-9);
    EXPECT_NEAR(b.pos.x(), 0.2 + 0.3, 1e-9);
    EXPECT_NEAR(a.vel.x(), -0.1, 1e-12);
    EXPECT_NEAR(b.vel.x(), 0.1, 1e-12);
    EXPECT_TRUE(flags[0].player && flags[1].player);
    EXPECT_FALSE(flags[0].ball);
    EXPECT_TRUE(touched.empty());
}

TEST(ServerPhysicsFormulas, BallAndPlayerCollision) {
    Fixture f;
    f.ball.pos = Vec2(0.3, 0.0);
    f.ball.vel = Vec2(-1.0, 0.0);
    std::vector<PlayerBody*> ps{&f.p};
    std::vector<CollisionFlags> flags;
    std::vector<int> touched;
    resolveCollisions(ps, f.ball, f.sp, true, nullptr, f.rng, &flags, &touched);
    EXPECT_NEAR(f.ball.pos.x(), 0.15 + 0.1925, 1e-9);
    EXPECT_NEAR(f.p.pos.x(), 0.15 - 0.1925, 1e-9);
    EXPECT_NEAR(f.ball.vel.x(), 0.1, 1e-12);
    EXPECT_TRUE(flags[0].ball);
    ASSERT_EQ(touched.size(), 1u);
    EXPECT_EQ(touched[0], 0);

    // Outside play_on the ball stays and only the player moves (to 0.385 + EPS).
    Fixture g;
    g.ball.pos = Vec2(0.3, 0.0);
    std::vector<PlayerBody*> qs{&g.p};
    resolveCollisions(qs, g.ball, g.sp, false, nullptr, g.rng, nullptr, nullptr);
    EXPECT_EQ(g.ball.pos, Vec2(0.3, 0.0));
    EXPECT_NEAR(g.p.pos.x(), 0.3 - 0.385, 1e-9);

    // The goalie holding the ball does not collide with it.
    Fixture h;
    h.ball.pos = Vec2(0.3, 0.0);
    std::vector<PlayerBody*> rs{&h.p};
    resolveCollisions(rs, h.ball, h.sp, false, &h.p, h.rng, nullptr, nullptr);
    EXPECT_EQ(h.p.pos, Vec2(0, 0));
}

TEST(ServerPhysicsFormulas, CoincidentAndChainedPlayersEndApart) {
    Fixture f;
    core::PlayerType t = f.type;
    std::vector<PlayerBody> bodies(4);
    for (auto& b : bodies) b.type = &t;
    bodies[0].pos = bodies[1].pos = Vec2(5, 5);  // exactly on top of each other
    bodies[2].pos = Vec2(5.3, 5);
    bodies[3].pos = Vec2(5.6, 5.1);
    std::vector<PlayerBody*> ps;
    for (auto& b : bodies) ps.push_back(&b);
    f.ball.pos = Vec2(30, 30);
    resolveCollisions(ps, f.ball, f.sp, true, nullptr, f.rng, nullptr, nullptr);
    for (size_t i = 0; i < bodies.size(); ++i) {
        EXPECT_TRUE(std::isfinite(bodies[i].pos.x()) && std::isfinite(bodies[i].pos.y()));
    }
    EXPECT_GT((bodies[0].pos - bodies[1].pos).norm(), 0.3);
}

// ---- goal posts and the field ------------------------------------------------------------

TEST(ServerPhysicsFormulas, BallBouncesOffPost) {
    Fixture f;
    const Vec2 post(52.5 - 0.06, 7.01 + 0.06);
    f.ball.pos = post - Vec2(1.0, 0.0);
    f.ball.vel = Vec2(1.5, 0.0);
    moveBall(f.ball, f.sp, f.rng);
    // Hits at 1 - 0.145 = 0.855 from the start, comes back 0.645.
    EXPECT_NEAR(f.ball.pos.x(), post.x() - 0.145 - 0.645, 1e-6);
    EXPECT_NEAR(f.ball.pos.y(), post.y(), 1e-6);
    EXPECT_NEAR(f.ball.vel.x(), -1.5 * 0.94, 1e-9);
}

TEST(ServerPhysicsFormulas, PlayerInsidePostPushedOut) {
    Fixture f;
    const Vec2 post(-(52.5 - 0.06), -(7.01 + 0.06));
    f.p.pos = post + Vec2(0.1, 0.0);
    f.p.vel = Vec2(-0.2, 0.0);
    bool hit = false;
    movePlayer(f.p, f.sp, f.rng, &hit);
    EXPECT_TRUE(hit);
    // Put on the circle (0.36; the server widens by 1 % while rounding leaves it inside),
    // the velocity towards the post reflected: moves away 0.2.
    EXPECT_GE(f.p.pos.x(), post.x() + 0.36 + 0.2 - 1e-9);
    EXPECT_LE(f.p.pos.x(), post.x() + 0.36 * 1.01 + 0.2 + 1e-9);
    EXPECT_NEAR(f.p.vel.x(), 0.2 * 0.4, 1e-9);
    Fixture g;
    g.p.vel = Vec2(0.5, 0.0);
    movePlayer(g.p, g.sp, g.rng, &hit);
    EXPECT_FALSE(hit);
}

TEST(ServerPhysicsFormulas, PlayersKeptInsideMargin) {
    PlayerBody p;
    p.pos = Vec2(60, 0);
    EXPECT_TRUE(keepInField(p));
    EXPECT_EQ(p.pos, Vec2(57.5, 0));
    p.pos = Vec2(0, -45);
    keepInField(p);
    EXPECT_EQ(p.pos, Vec2(0, -39));
    p.pos = Vec2(58, 40);  // nearer to the vertical edge
    keepInField(p);
    EXPECT_EQ(p.pos, Vec2(57.5, 39));
    p.pos = Vec2(10, 10);
    EXPECT_FALSE(keepInField(p));
}

// ---- stamina -----------------------------------------------------------------------------

TEST(ServerPhysicsFormulas, StaminaThresholds) {
    core::ServerParams sp;
    core::PlayerType t = core::defaultPlayerType(sp);
    PlayerBody p;
    p.type = &t;
    p.stamina = 2400;  // <= 0.3 * 8000: recovery and effort drop
    updateStamina(p, sp);
    EXPECT_NEAR(p.recovery, 0.998, 1e-15);
    EXPECT_NEAR(p.effort, 0.995, 1e-15);
    EXPECT_NEAR(p.stamina, 2400 + 0.998 * 45, 1e-9);
    EXPECT_NEAR(p.capacity, 130600 - 0.998 * 45, 1e-9);

    p.stamina = 5000;  // >= 0.6 * 8000: effort rises
    p.effort = 0.9;
    updateStamina(p, sp);
    EXPECT_NEAR(p.effort, 0.91, 1e-15);

    p.stamina = 7990;
    p.recovery = 1.0;
    p.capacity = 1000;
    updateStamina(p, sp);
    EXPECT_EQ(p.stamina, 8000);
    EXPECT_EQ(p.capacity, 990);

    p.stamina = 3000;
    p.capacity = 10;
    updateStamina(p, sp);
    EXPECT_EQ(p.stamina, 3010);
    EXPECT_EQ(p.capacity, 0);
    updateStamina(p, sp);
    EXPECT_EQ(p.stamina, 3010);  // capacity exhausted: no recovery

    p.recovery = 0.5;
    p.effort = 0.6;
    p.stamina = 100;
    updateStamina(p, sp);
    EXPECT_EQ(p.recovery, 0.5);  // floors
    EXPECT_EQ(p.effort, 0.6);

    sp.stamina_capacity = -1;  // unlimited
    p.capacity = 0;
    p.stamina = 3000;
    updateStamina(p, sp);
    EXPECT_EQ(p.stamina, 3000 + 0.5 * 45);
    EXPECT_EQ(p.capacity, 0);
}

TEST(ServerPhysicsFormulas, RecoverAllRestoresTypeValues) {
    core::ServerParams sp;
    core::PlayerType t = core::defaultPlayerType(sp);
    t.effort_max = 0.94;
    PlayerBody p;
    p.type = &t;
    p.stamina = 10;
    p.effort = 0.6;
    p.recovery = 0.5;
    p.capacity = 0;
    recoverAll(p, sp);
    EXPECT_EQ(p.stamina, 8000);
    EXPECT_EQ(p.effort, 0.94);
    EXPECT_EQ(p.recovery, 1.0);
    EXPECT_EQ(p.capacity, 130600);
}

TEST(ServerPhysicsFormulas, NonFiniteArgumentsNeverReachTheState) {
    Fixture f;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    f.ball.pos = Vec2(0.5, 0.0);
    turn(f.p, f.sp, nan, f.rng);
    turnNeck(f.p, f.sp, inf);
    kick(f.p, f.ball, f.sp, nan, inf, f.rng);
    tackle(f.p, f.ball, f.sp, nan, false, true, f.rng);
    goalieCatch(f.p, f.ball, f.sp, -inf, f.rng);
    setDash(f.p, f.sp, inf, nan);
    applyLegs(f.p, f.sp, f.rng);
    movePlayer(f.p, f.sp, f.rng, nullptr);
    moveBall(f.ball, f.sp, f.rng);
    for (double v : {f.p.pos.x(), f.p.pos.y(), f.p.vel.x(), f.p.body, f.p.neck, f.p.stamina,
                     f.ball.pos.x(), f.ball.vel.y()}) {
        EXPECT_TRUE(std::isfinite(v));
    }
}

}  // namespace
}  // namespace fuzzball::server::physics
