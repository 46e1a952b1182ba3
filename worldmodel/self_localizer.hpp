// Self-localisation from one `see`: the pose (position and global head direction) that best
// explains the seen flags, goals and lines.
//
// Method: Gauss-Newton maximum a posteriori estimate over (x, y, head) with one distance and
// one bearing residual per landmark, a heading (and distance) residual per line and the
// motion-predicted pose as a Gaussian prior. Why not a particle filter: the errors of a see
// are small, bounded and known per observation (the inverse quantisation model gives each
// distance its own standard deviation, 0.3% of the distance for flags), the likelihood is
// unimodal once the heading is fixed, and 3-5 iterations over <= 55 landmarks cost a few
// microseconds, where a particle filter needs thousands of particles for the same precision.
// The prior is checked first against the see-only estimate (Mahalanobis gate) and dropped
// when they disagree (collisions, trainer moves), so a bad prediction never drags the pose.
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/field.hpp"
#include "core/messages/see.hpp"
#include "worldmodel/observation_model.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

struct PosePrior {
    bool has_pos = false;
    Vec2 pos = Vec2::Zero();
    Eigen::Matrix2d pos_cov = Eigen::Matrix2d::Identity();
    bool has_head = false;
    double head_rad = 0.0;
    double head_var = 1.0;
    // The focus point relative to the head (sense_body focus_point); 0: the observer.
    double focus_dist_m = 0.0;
    double focus_dir_rad = 0.0;
};

struct PoseEstimate {
    bool ok = false;
    Vec2 pos = Vec2::Zero();
    double head_rad = 0.0;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Identity();  // (x, y, head)
    int landmarks_used = 0;
    int lines_used = 0;
    bool prior_used = false;      // the prediction was fused in
    bool prior_rejected = false;  // the prediction disagreed with the see and was dropped
};

class SelfLocalizer {
public:
    explicit SelfLocalizer(double goal_width = 14.02);
    void setGoalWidth(double goal_width);

    PoseEstimate localize(const core::msg::SeeMessage& see, const ObservationModel& om,
                          const PosePrior& prior) const;

private:
    std::array<Vec2, core::field::kLandmarkCount> landmarks_;
    std::array<bool, core::field::kLandmarkCount> goal_{};
};

// Global head direction(s) implied by a seen line, assuming the observer is inside the pitch
// (flip by pi when it stands beyond that line). Exposed for tests.
double headFromLine(core::field::LineId line, double dir_deg);

}  // namespace fuzzball::wm
