// Turns a seen movable object (ball or player: distance, direction, optional distance and
// direction change) into a global position and velocity with covariances, using the
// observer's own pose and velocity and the inverse quantisation model.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "worldmodel/observation_model.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

// What the observer knows about itself at the time of the see.
struct ObserverView {
    Vec2 pos = Vec2::Zero();
    Eigen::Matrix2d pos_cov = Eigen::Matrix2d::Zero();
    double head_rad = 0.0;  // global body + neck
    double head_var = 0.0;
    Vec2 vel = Vec2::Zero();
    double vel_sigma = 0.0;
    double focus_dist_m = 0.0;  // focus point relative to the head (0: the observer)
    double focus_dir_rad = 0.0;
};

struct MovableObservation {
    Vec2 pos = Vec2::Zero();
    Eigen::Matrix2d pos_cov = Eigen::Matrix2d::Identity();
    bool has_vel = false;
    Vec2 vel = Vec2::Zero();
    Eigen::Matrix2d vel_cov = Eigen::Matrix2d::Identity();
    double dist = 0.0;            // estimated true distance
    double global_dir_rad = 0.0;  // direction from the observer
};

MovableObservation observeMovable(const ObserverView& self, const ObservationModel& om,
                                  double dist_printed, double dir_deg,
                                  std::optional<double> dist_chg, std::optional<double> dir_chg);

}  // namespace fuzzball::wm
