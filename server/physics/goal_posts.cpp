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

// p inside the bounding box of begin and end (borders included). For an axis-parallel step the
// box is flat, so a hit point computed a rounding error off the line is not "between": the
// server then misses the post in the sweep and resolves the overlap in the next step instead.
bool between(const Vec2& p, Vec2 begin, Vec2 end) {
    if (begin.x() > end.x()) std::swap(begin, end);
    if (p.x() < begin.x() || p.x() > end.x()) return false;
    return begin.y() < end.y() ? begin.y() <= p.y() && p.y() <= end.y()
                               : begin.y() >= p.y() && p.y() >= end.y();
}

// The nearer point where the segment begin->end meets the circle, computed as the server does:
// the two crossings of the infinite line with the circle (relative to its centre), kept when
// between() the end points. A segment that starts on the circle and leaves it (or only touches
// it) does not count.
bool firstHit(const Vec2& begin_abs, const Vec2& end_abs, const Post& post, Vec2* hit) {
    if (begin_abs == end_abs) return false;
    if ((begin_abs - end_abs).norm() < (begin_abs - post.center).norm() - post.radius)
        return false;  // cannot reach the circle
    const Vec2 b = begin_abs - post.center, e = end_abs - post.center;
    const double dx = e.x() - b.x(), dy = e.y() - b.y();
    const double dr2 = dx * dx + dy * dy;
    const double det = b.x() * e.y() - e.x() * b.y();
    double disc = post.radius * post.radius * dr2 - det * det;
    if (disc <= 0.0) return false;  // misses or is tangent
    disc = std::sqrt(disc);
    const double x1 = (det * dy + dx * disc) / dr2, x2 = (det * dy - dx * disc) / dr2;
    const double y1 = (-det * dx + std::abs(dy) * disc) / dr2, y2 = (-det * dx - std::abs(dy) * disc) / dr2;
    Vec2 first = dy < 0.0 ? Vec2(x2, y1) : Vec2(x1, y1);
    Vec2 second = dy < 0.0 ? Vec2(x1, y2) : Vec2(x2, y2);
    const bool in1 = between(first, b, e), in2 = between(second, b, e);
    if (!in1 && !in2) return false;
    Vec2 inter;
    bool other_in = false;
    if (!in1) {
        inter = second;
    } else if (!in2) {
        inter = first;
    } else {
        const bool first_nearer = (b - first).norm() < (b - second).norm();
        inter = first_nearer ? first : second;
        other_in = true;
    }
    if (inter == b && !other_in) return false;  // tangent and moving away
    *hit = inter + post.center;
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
