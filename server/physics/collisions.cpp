// Overlap resolution after all objects moved (rcssserver Stadium::collisions, reference 4.3).
// Positions only are tested (end of step), so fast objects can pass through each other.
// Each pass sums the corrected positions an object gets from every overlap it takes part in
// and moves it to their mean; passes repeat (at most 10) while anything overlapped.
#include <algorithm>
#include <cmath>

#include "server/physics/physics.hpp"
#include "server/physics/random.hpp"

namespace fuzzball::server::physics {

namespace {

using core::kEps;
using core::kPi;

struct Mover {
    Vec2* pos;
    Vec2* vel;
    double size;
    Vec2 sum{0.0, 0.0};
    int count = 0;
    bool collided = false;

    void collide(const Vec2& p) {
        sum += p;
        ++count;
        collided = true;
    }
    void settle() {
        if (count > 0) *pos = sum / static_cast<double>(count);
        sum = Vec2(0.0, 0.0);
        count = 0;
    }
};

// Both objects step away from their midpoint so that they just touch.
void separate(Mover& a, Mover& b, Rng& rng) {
    const Vec2 mid = (*a.pos + *b.pos) / 2.0;
    Vec2 mid2a = *a.pos - mid;
    Vec2 mid2b = *b.pos - mid;
    const double half = (a.size + b.size) / 2.0 + kEps;
    if (*a.pos == *b.pos || (mid2a.norm() < kEps && mid2b.norm() < kEps)) {
        const double a_ang = uniform(rng, -kPi, kPi);
        const double b_ang = core::normalizeAngle(a_ang + kPi);
        mid2a = core::polar(half, a_ang);
        mid2b = core::polar(half, b_ang);
    } else {
        mid2a *= half / std::max(mid2a.norm(), kEps);
        mid2b *= half / std::max(mid2b.norm(), kEps);
    }
    Vec2 apos = mid + mid2a;
    Vec2 bpos = mid + mid2b;
    const double touch2 = (a.size + b.size) * (a.size + b.size);
    // Rounding can leave them a hair too close: widen by 0.01 % steps.
    for (int n = 0; (apos - bpos).squaredNorm() < touch2 && n < 10; ++n) {
        mid2a *= 1.0001;
        mid2b *= 1.0001;
        apos = mid + mid2a;
        bpos = mid + mid2b;
    }
    a.collide(apos);
    b.collide(bpos);
}

// Outside play_on the ball is fixed and only the player is pushed off it.
void pushOffBall(Mover& ball, Mover& player, Rng& rng) {
    const double dist = ball.size + player.size + kEps;
    Vec2 b2p;
    if (*ball.pos == *player.pos) {
        b2p = core::polar(dist, uniform(rng, -kPi, kPi));
    } else {
        b2p = *player.pos - *ball.pos;
        b2p *= dist / std::max(b2p.norm(), kEps);
    }
    ball.collide(*ball.pos);
    player.collide(*ball.pos + b2p);
}

}  // namespace

void resolveCollisions(std::vector<PlayerBody*>& players, BallBody& ball,
                       const core::ServerParams& sp, bool play_on, const PlayerBody* holder,
                       Rng& rng, std::vector<CollisionFlags>* flags,
                       std::vector<int>* ball_touched_by, const BallTouchHandler& on_ball_touch) {
    const size_t n = players.size();
    if (flags) flags->assign(n, CollisionFlags{});
    if (ball_touched_by) ball_touched_by->clear();

    Mover b{&ball.pos, &ball.vel, sp.ball_size};
    std::vector<Mover> ps;
    ps.reserve(n);
    for (PlayerBody* p : players) ps.push_back(Mover{&p->pos, &p->vel, p->type->player_size});

    bool any = false;
    int passes = 10;
    do {
        any = false;
        for (size_t i = 0; i < n; ++i) {
            if (players[i] == holder) continue;
            const double touch = b.size + ps[i].size;
            if ((*b.pos - *ps[i].pos).squaredNorm() >= touch * touch) continue;
            any = true;
            if (flags) (*flags)[i].ball = true;
            if (ball_touched_by && std::find(ball_touched_by->begin(), ball_touched_by->end(),
                                             static_cast<int>(i)) == ball_touched_by->end()) {
                ball_touched_by->push_back(static_cast<int>(i));
            }
            if (on_ball_touch) play_on = on_ball_touch(static_cast<int>(i));
            if (play_on) {
                separate(b, ps[i], rng);
            } else {
                pushOffBall(b, ps[i], rng);
            }
        }
        for (size_t i = 0; i + 1 < n; ++i) {
            for (size_t j = i + 1; j < n; ++j) {
                const double touch = ps[i].size + ps[j].size;
                if ((*ps[i].pos - *ps[j].pos).squaredNorm() >= touch * touch) continue;
                any = true;
                if (flags) {
                    (*flags)[i].player = true;
                    (*flags)[j].player = true;
                }
                separate(ps[i], ps[j], rng);
            }
        }
        b.settle();
        for (Mover& m : ps) m.settle();
    } while (any && --passes > 0);

    // Every object that collided bounces back once, however many passes it took.
    if (b.collided) *b.vel *= -0.1;
    for (Mover& m : ps) {
        if (m.collided) *m.vel *= -0.1;
    }
}

}  // namespace fuzzball::server::physics
