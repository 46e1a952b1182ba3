// Goal posts as circles of radius 0.06 at (±(52.5−0.06), ±(goal_width/2+0.06)); an object of
// radius r meets the circle of radius 0.06 + r. Behaviour follows the server's rules: the post
// considered is the one in the object's quadrant, an overlap is resolved first, then the step
// is swept and reflected at each hit.
#include "server/physics/goal_posts.hpp"

#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "server/physics/random.hpp"

namespace fuzzball::server::physics {

namespace {

using core::kEps;
using core::kPi;

struct Post {
    Vec2 center;
    double radius;
    bool operator!=(const Post& o) const { return center != o.center || radius != o.radius; }
};

Post nearestPost(const Vec2& pos, double size, const core::ServerParams& sp) {
    const double r = core::field::kGoalPostRadius;
    const double x = core::field::kHalfLength - r;
    const double y = sp.goal_width * 0.5 + r;
    return Post{Vec2(pos.x() > 0.0 ? x : -x, pos.y() > 0.0 ? y : -y), r + size};
}

// Mirrors v's component along `axis` (an elastic bounce off a surface normal to it).
Vec2 reflectAlong(const Vec2& v, const Vec2& axis) {
    const double th = core::angleOf(axis);
    Vec2 local = core::rotate(v, -th);
    local.x() = -local.x();
    return core::rotate(local, th);
}

// First point where the segment begin->end enters the circle. A segment that starts on the
// circle and leaves it (or only touches it) does not count.
bool firstHit(const Vec2& begin, const Vec2& end, const Post& post, Vec2* hit) {
    if (begin == end) return false;
    const Vec2 d = end - begin;
    const Vec2 f = begin - post.center;
    if (d.norm() < f.norm() - post.radius) return false;  // cannot reach the circle
    const double a = d.squaredNorm();
    const double half_b = f.dot(d);
    const double disc = half_b * half_b - a * (f.squaredNorm() - post.radius * post.radius);
    if (disc <= 0.0) return false;  // misses or is tangent
    const double root = std::sqrt(disc);
    const double t1 = (-half_b - root) / a;
    const double t2 = (-half_b + root) / a;
    const bool in1 = t1 >= 0.0 && t1 <= 1.0;
    const bool in2 = t2 >= 0.0 && t2 <= 1.0;
    if (!in1 && !in2) return false;
    const double t = in1 ? t1 : t2;
    const bool other_in = in1 ? in2 : false;
    if (t == 0.0 && !other_in) return false;
    *hit = begin + t * d;
    return true;
}

}  // namespace

PostStep stepWithPosts(Vec2 pos, Vec2 vel, double size, const core::ServerParams& sp, Rng& rng) {
    PostStep out;
    Post post = nearestPost(pos, size, sp);

    // Overlap (moved there, or pushed by a collision): put the object on the circle, bounce.
    for (int guard = 0; (pos - post.center).norm() < post.radius && guard < 8; ++guard) {
        Vec2 diff = pos - post.center;
        if (diff.x() == 0.0 && diff.y() == 0.0) {
            diff = core::polar(post.radius, uniform(rng, -kPi, kPi));
        } else {
            diff *= post.radius / std::max(diff.norm(), kEps);
        }
        pos = post.center + diff;
        for (int grow = 0; (pos - post.center).norm() < post.radius && grow < 100; ++grow) {
            diff *= 1.01;
            pos = post.center + diff;
        }
        if (vel.x() != 0.0 || vel.y() != 0.0) vel = reflectAlong(vel, post.center - pos);
        post = nearestPost(pos, size, sp);
        out.collided = true;
    }

    // Sweep the step; every hit reflects the rest of the way and the velocity's direction.
    Vec2 new_pos = pos + vel;
    Post second = nearestPost(new_pos, size, sp);
    Vec2 hit;
    for (int guard = 0; guard < 16 && pos != new_pos; ++guard) {
        const Post* hit_post = nullptr;
        if (firstHit(pos, new_pos, post, &hit)) {
            hit_post = &post;
        } else if (post != second && firstHit(pos, new_pos, second, &hit)) {
            hit_post = &second;
        }
        if (!hit_post) break;
        pos = hit;
        Vec2 rest = new_pos - pos;
        const Vec2 to_center = hit_post->center - pos;
        pos += core::polar(kEps, core::angleOf(to_center) + kPi);  // step off the surface
        rest = reflectAlong(rest, to_center);
        new_pos = pos + rest;
        post = nearestPost(pos, size, sp);
        second = nearestPost(new_pos, size, sp);
        vel = core::polar(vel.norm(), core::angleOf(rest));
        out.collided = true;
    }
    out.pos = new_pos;
    out.vel = vel;
    return out;
}

}  // namespace fuzzball::server::physics
