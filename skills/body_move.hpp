// Body_TurnToAngle / Body_TurnToPoint / Body_GoToPoint: the movement skills. Each returns the
// one body command for this cycle (or nothing when already there).
#pragma once

#include <optional>

#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::skills {

// A turn toward a global (team-frame) direction, compensating the inertia at the current
// speed. Returns nothing if already within tolerance.
std::optional<BodyCommand> turnToAngle(const WorldView& w, double dir_rad,
                                       double tolerance_rad = 0.02);
std::optional<BodyCommand> turnToPoint(const WorldView& w, const Vec2& point,
                                       double tolerance_rad = 0.02);

struct GoToOptions {
    double dist_tolerance_m = 0.5;
    double max_power = 100.0;
    // Stamina kept in reserve: below this the dash power falls so the player never runs dry
    // (effort would drop for the rest of the half).
    double stamina_reserve = 3500.0;
    // Turn first when the target is off by more than this; dash straight otherwise.
    double angle_tolerance_rad = 0.25;
    // Allow dashing backwards (dir 180) for short distances behind the player.
    bool allow_back_dash = true;
    // Slow down near the target so the player stops on it instead of overshooting.
    bool stop_at_target = true;
    // Within the angle tolerance, dash toward the target with a dash direction instead of
    // straight ahead: the run stays on the line to it without a turn.
    bool steer_dash = false;
    double steer_within_m = 6.0;  // ... only this near the target
};

// Go to a point: turn when the target is off to the side, else dash with a power that
// respects stamina and brakes before the target. Nothing when within tolerance.
std::optional<BodyCommand> goToPoint(const WorldView& w, const Vec2& target,
                                     const GoToOptions& opt = {});

// Go to a point without turning away from `face`: a dash toward the target relative to the
// body (weaker sideways and backwards, the server's dash rates), braked before it. Turns to
// `face` first when it is more than `face_tolerance_rad` off the body. Nothing when within
// the distance tolerance (angle_tolerance_rad, steer_dash and allow_back_dash are not used).
std::optional<BodyCommand> goToPointFacing(const WorldView& w, const Vec2& target, const Vec2& face,
                                           double face_tolerance_rad, const GoToOptions& opt = {});

// Dash power that keeps the stamina above the reserve (recovering stamina_inc_max per cycle).
double staminaAwarePower(const WorldView& w, double wanted_power, double reserve);

// The dash power the player's stamina capacity affords on average over the rest of the game
// (stamina capacity + stamina above the reserve, over the cycles left): every point of
// stamina spent is recovered from the capacity. The server restores the capacity at the
// second half's kick-off, so this is half the half's budget in the first half: measured
// against helios-base, budgeting each half on its own (twice the power in the first half)
// played worse (docs/strength.md).
double capacityPower(const WorldView& w, double reserve);

}  // namespace fuzzball::skills
