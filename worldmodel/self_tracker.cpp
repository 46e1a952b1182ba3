// Dead reckoning of the player's own pose; see self_tracker.hpp.
#include "worldmodel/self_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "core/field.hpp"

namespace fuzzball::wm {

namespace {

// The printed integer is the value truncated toward 0: the middle of its unit interval.
double untruncate(double v) {
    if (v > 0) return v + 0.5;
    if (v < 0) return v - 0.5;
    return 0.0;
}

bool moveAllowed(core::PlayMode m, bool goalie) {
    using core::PlayMode;
    return m == PlayMode::BeforeKickOff || m == PlayMode::AfterGoal_L ||
           m == PlayMode::AfterGoal_R || (goalie && (m == PlayMode::FreeKick_L || m == PlayMode::FreeKick_R));
}

constexpr double kPerCycleDrift = 0.004;  // m: model error of one dead-reckoning step
constexpr double kCollisionSigma = 0.3;   // m: where the push-apart of a collision left us

}  // namespace

void SelfTracker::reset() {
    s_ = SelfState{};
    s_.type_id = type_.id;
    pos_cov_ = Eigen::Matrix2d::Identity() * 1e4;
    body_var_ = 10.0;
    neck_cmd_deg_ = 0.0;
}

void SelfTracker::applyCommands(const std::vector<core::PlayerCommand>& commands,
                                core::PlayMode mode, const core::ServerParams& sp,
                                double side_sign, bool frozen) {
    const double prev_speed = s_.vel.norm();
    for (const auto& c : commands) {
        std::visit(
            [&](const auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, core::cmd::Turn>) {
                    if (frozen) return;
                    turned_ = true;
                    const double m = std::clamp(v.moment, sp.minmoment, sp.maxmoment);
                    const double eff = core::deg2rad(m) / (1.0 + type_.inertia_moment * prev_speed);
                    s_.body_rad = core::normalizeAngle(s_.body_rad + eff);
                    // Turn noise: uniform +-player_rand of the effect.
                    body_var_ += (sp.player_rand * eff) * (sp.player_rand * eff) / 3.0;
                } else if constexpr (std::is_same_v<T, core::cmd::TurnNeck>) {
                    const double m = std::clamp(v.moment, sp.minneckmoment, sp.maxneckmoment);
                    neck_cmd_deg_ = std::clamp(neck_cmd_deg_ + m, sp.minneckang, sp.maxneckang);
                } else if constexpr (std::is_same_v<T, core::cmd::Move>) {
                    if (!moveAllowed(mode, s_.goalie)) return;
                    s_.pos = Vec2(v.x * side_sign, v.y * side_sign);
                    pos_cov_ = Eigen::Matrix2d::Identity() * 1e-4;
                    s_.localized = true;
                    moved_ = true;
                }
            },
            c);
    }
}

void SelfTracker::updateNeck(double reported_deg) {
    // head_angle is the neck truncated toward 0 (turn_neck 30 reads 29): keep the commanded
    // sum while it is consistent with the report, else take the middle of the report's interval.
    const double diff = neck_cmd_deg_ - reported_deg;
    const bool consistent = neck_cmd_deg_ >= 0 ? (diff > -1e-6 && diff < 1.0 + 1e-6)
                                               : (diff < 1e-6 && diff > -1.0 - 1e-6);
    if (!consistent) neck_cmd_deg_ = untruncate(reported_deg);
    s_.neck_rad = core::deg2rad(neck_cmd_deg_);
}

void SelfTracker::updateVelocity() {
    s_.vel = core::polar(speed_, s_.faceRad() + speed_dir_rad_);
    // Speed printed to 0.01, direction truncated to 1 degree, plus the heading's uncertainty.
    const double dir_sigma = core::deg2rad(1.0) / std::sqrt(12.0) + std::sqrt(body_var_);
    vel_sigma_ = std::hypot(0.01 / std::sqrt(12.0), speed_ * dir_sigma);
}

// A turn leaves the velocity's direction as it was (no dash shares its step, and the step's
// noise turns it by a few degrees at most), so our speed's direction relative to the head, as
// sense_body reports it, measures the new body direction. The turn's own noise (player_rand
// of its effect) is larger than this measurement's for turns beyond about 40 degrees.
void SelfTracker::bodyFromVelocity(const Vec2& vel_before, double vel_sigma_before,
                                   double player_rand) {
    constexpr double kMinSpeed = 0.1;  // m/cycle: slower, the printed 0.01 steps blur the direction
    const double before = vel_before.norm();
    if (before < kMinSpeed || speed_ < kMinSpeed * 0.5) return;
    const double measured = core::angleOf(vel_before) - s_.neck_rad - speed_dir_rad_;
    // The step's noise is uniform in a disc of player_rand * speed: (rand^2 / 6) rad^2 across;
    // the printed direction is truncated to a degree; the old direction had its own error.
    const double truncation = std::pow(core::deg2rad(1.0), 2) / 12.0;
    const double old_dir = std::pow(vel_sigma_before / before, 2);
    const double var = player_rand * player_rand / 6.0 + truncation + old_dir;
    const double k = body_var_ / (body_var_ + var);
    s_.body_rad = core::normalizeAngle(s_.body_rad + k * core::normalizeAngle(measured - s_.body_rad));
    body_var_ = body_var_ * var / (body_var_ + var);
}

void SelfTracker::onSenseBody(const core::msg::SenseBodyMessage& sb, bool step,
                              core::PlayMode mode,
                              const std::vector<core::PlayerCommand>& commands,
                              const core::ServerParams& sp, double side_sign) {
    s_.stamina = sb.stamina;
    s_.effort = sb.effort;
    if (sb.capacity) s_.capacity = *sb.capacity;
    s_.focus_dist_m = sb.focus_point_dist_m.value_or(0.0);
    s_.focus_dir_rad = core::deg2rad(sb.focus_point_dir_deg.value_or(0.0));
    moved_ = false;
    turned_ = false;
    const Vec2 vel_before = s_.vel;
    const double vel_sigma_before = vel_sigma_;
    if (step) {
        const bool frozen = sb.tackle_expires_cycles > 0;
        applyCommands(commands, mode, sp, side_sign, frozen);
        if (s_.stamina <= sp.recover_dec_thr * sp.stamina_max)
            s_.recovery = std::max(sp.recover_min, s_.recovery - sp.recover_dec);
        ++s_.pose_age_cycles;
    }
    updateNeck(sb.head_angle_deg);
    speed_ = sb.speed_m_per_cycle;
    speed_dir_rad_ = core::deg2rad(untruncate(sb.speed_dir_deg));
    const bool collided = sb.collision_ball || sb.collision_player || sb.collision_post;
    if (step && turned_ && !moved_ && !collided)
        bodyFromVelocity(vel_before, vel_sigma_before, sp.player_rand);
    updateVelocity();
    if (!step || moved_) return;
    const double decay = std::max(type_.player_decay, 1e-3);
    Vec2 disp = s_.vel / decay;
    double extra = kPerCycleDrift;
    if (sb.collision_ball || sb.collision_player || sb.collision_post) {
        // vel *= -0.1 after the collision: undo it, and the push-apart is unknown.
        disp = -10.0 * disp;
        if (disp.norm() > type_.player_speed_max) disp *= type_.player_speed_max / disp.norm();
        extra = kCollisionSigma;
    }
    s_.pos += disp;
    // The server keeps players inside the pitch plus its margin.
    const double xmax = core::field::kHalfLength + core::field::kMargin;
    const double ymax = core::field::kHalfWidth + core::field::kMargin;
    s_.pos.x() = std::clamp(s_.pos.x(), -xmax, xmax);
    s_.pos.y() = std::clamp(s_.pos.y(), -ymax, ymax);
    const double along = disp.norm() * std::sqrt(body_var_);
    const double q = extra * extra + (vel_sigma_ / decay) * (vel_sigma_ / decay) + along * along;
    pos_cov_ += Eigen::Matrix2d::Identity() * q;
    s_.pos_sigma_m = std::sqrt(pos_cov_.trace() / 2.0);
    s_.body_sigma_rad = std::sqrt(body_var_);
}

PosePrior SelfTracker::prior() const {
    PosePrior p;
    p.has_pos = s_.localized;
    p.pos = s_.pos;
    p.pos_cov = pos_cov_;
    p.has_head = s_.localized || body_var_ < 1.0;
    p.head_rad = s_.faceRad();
    p.head_var = body_var_;
    p.focus_dist_m = s_.focus_dist_m;
    p.focus_dir_rad = s_.focus_dir_rad;
    return p;
}

void SelfTracker::onPose(const PoseEstimate& pose) {
    if (!pose.ok) return;
    s_.pos = pose.pos;
    pos_cov_ = pose.cov.topLeftCorner<2, 2>();
    s_.body_rad = core::normalizeAngle(pose.head_rad - s_.neck_rad);
    body_var_ = pose.cov(2, 2);
    s_.localized = true;
    s_.pose_age_cycles = 0;
    s_.pos_sigma_m = std::sqrt(pos_cov_.trace() / 2.0);
    s_.body_sigma_rad = std::sqrt(body_var_);
    updateVelocity();
}

void SelfTracker::setExact(const Vec2& pos, const Vec2& vel, double body_rad, double neck_rad) {
    s_.pos = pos;
    s_.vel = vel;
    s_.body_rad = body_rad;
    s_.neck_rad = neck_rad;
    neck_cmd_deg_ = core::rad2deg(neck_rad);
    pos_cov_ = Eigen::Matrix2d::Identity() * 1e-8;
    body_var_ = 1e-10;
    vel_sigma_ = 1e-5;
    s_.localized = true;
    s_.pose_age_cycles = 0;
    s_.pos_sigma_m = 1e-4;
    s_.body_sigma_rad = 1e-5;
}

void SelfTracker::setStamina(double stamina, double effort, double recovery, double capacity) {
    s_.stamina = stamina;
    s_.effort = effort;
    s_.recovery = recovery;
    s_.capacity = capacity;
}

}  // namespace fuzzball::wm
