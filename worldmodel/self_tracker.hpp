// The player's own state between sees: dead reckoning from sense_body (the reported speed is
// the true post-step velocity, so the step's displacement is speed / player_decay) and from the
// commands the player sent (turn, turn_neck, move), corrected by each see's pose estimate.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/commands/player_command.hpp"
#include "core/messages/sense_body.hpp"
#include "core/params.hpp"
#include "core/play_mode.hpp"
#include "worldmodel/self_localizer.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

class SelfTracker {
public:
    const SelfState& state() const { return s_; }
    const Eigen::Matrix2d& posCov() const { return pos_cov_; }
    double bodyVar() const { return body_var_; }
    // Standard deviation of the own velocity estimate (m/cycle, per axis).
    double velSigma() const { return vel_sigma_; }

    void setType(const core::PlayerType& t) { type_ = t; s_.type_id = t.id; }
    const core::PlayerType& type() const { return type_; }
    void setGoalie(bool g) { s_.goalie = g; }
    // Initial body direction before any see (right players face global 0 too, reference 1.8).
    void reset();

    // One simulation step ended with this sense_body; `commands` are those sent in the cycle
    // before it. `step` is false for an extra (requested) sense_body within the same step.
    void onSenseBody(const core::msg::SenseBodyMessage& sb, bool step, core::PlayMode mode,
                     const std::vector<core::PlayerCommand>& commands,
                     const core::ServerParams& sp, double side_sign);
    // The prior for the localiser (pose predicted for this cycle).
    PosePrior prior() const;
    // Fuses a see's pose estimate.
    void onPose(const PoseEstimate& pose);
    // A fullstate entry: exact values.
    void setExact(const Vec2& pos, const Vec2& vel, double body_rad, double neck_rad);
    void setStamina(double stamina, double effort, double recovery, double capacity);

private:
    void applyCommands(const std::vector<core::PlayerCommand>& commands, core::PlayMode mode,
                       const core::ServerParams& sp, double side_sign, bool frozen);
    void updateNeck(double reported_deg);
    void updateVelocity();
    void bodyFromVelocity(const Vec2& vel_before, double vel_sigma_before, double player_rand);

    SelfState s_;
    core::PlayerType type_;
    Eigen::Matrix2d pos_cov_ = Eigen::Matrix2d::Identity() * 1e4;
    double body_var_ = 10.0;
    double vel_sigma_ = 0.01;
    double neck_cmd_deg_ = 0.0;   // neck angle from the turn_neck commands (exact, untruncated)
    double speed_ = 0.0;          // sense_body amount
    double speed_dir_rad_ = 0.0;  // sense_body direction relative to the head, de-truncated
    bool moved_ = false;  // a move command put us somewhere exact this step
    bool turned_ = false;  // the step's body command was a turn (so no dash pushed us)
};

}  // namespace fuzzball::wm
