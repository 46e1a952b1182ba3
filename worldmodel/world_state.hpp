// The read-only state the world model offers the decision layers: self, ball and other
// players, each with its uncertainty and age. Global coordinates (x toward the right goal,
// y downwards, as the server's), radians, metres and metres per cycle throughout; the
// WorldModel offers helpers for the team's own frame.
#pragma once

#include <optional>

#include "core/geometry.hpp"
#include "core/messages/common.hpp"

namespace fuzzball::wm {

using core::Vec2;
using Side = core::msg::Side;

// The player itself. pos/vel/body are the estimate after the latest sensor message.
struct SelfState {
    Vec2 pos = Vec2::Zero();
    Vec2 vel = Vec2::Zero();  // after this cycle's decay, as sense_body reports it
    double body_rad = 0.0;    // global body direction
    double neck_rad = 0.0;    // relative to the body
    // The focus point relative to the head, as sense_body reports it (0 m: the observer).
    double focus_dist_m = 0.0;
    double focus_dir_rad = 0.0;
    double stamina = 8000.0;
    double effort = 1.0;
    double recovery = 1.0;   // not sensed: modelled from stamina
    double capacity = 130600.0;
    int type_id = 0;
    bool goalie = false;
    // Standard deviation of the position (m) and of the body angle (rad) the filter believes.
    double pos_sigma_m = 100.0;
    double body_sigma_rad = 3.14;
    // Cycles since the pose was last corrected by a see (0: this cycle); large if never.
    int pose_age_cycles = 1000;
    bool localized = false;  // a see or a move has fixed the pose at least once

    double faceRad() const { return core::normalizeAngle(body_rad + neck_rad); }
    // 1 for a pose measured this cycle, falling with the position uncertainty.
    double confidence() const { return localized ? 1.0 / (1.0 + pos_sigma_m) : 0.0; }
};

struct BallState {
    Vec2 pos = Vec2::Zero();
    Vec2 vel = Vec2::Zero();
    double pos_sigma_m = 100.0;
    double vel_sigma_m = 10.0;
    int pos_age_cycles = 1000;  // cycles since the ball was last seen or heard from a teammate
    int seen_age_cycles = 1000;  // cycles since we saw it ourselves
    int vel_age_cycles = 1000;  // cycles since its velocity was last measured (dist/dir change)
    bool known = false;         // seen at least once and not declared lost
    double confidence() const { return known ? 1.0 / (1.0 + pos_sigma_m) : 0.0; }
};

// Another player, identified (side and unum known) or not yet.
struct PlayerState {
    std::optional<Side> side;  // unknown only for a close (P) observation
    int unum = 0;              // 0 when the uniform number was never seen for this track
    bool goalie = false;
    Vec2 pos = Vec2::Zero();
    Vec2 vel = Vec2::Zero();
    bool vel_known = false;  // measured from dist/dir change (fully identified, near players)
    std::optional<double> body_rad;  // global, when seen close enough
    std::optional<double> face_rad;
    int type_id = -1;                // -1: unknown (opponents)
    double pos_sigma_m = 100.0;
    int age_cycles = 1000;  // cycles since last seen
    bool tackling = false;
    bool kicking = false;
    double confidence() const { return 1.0 / (1.0 + pos_sigma_m); }
};

}  // namespace fuzzball::wm
