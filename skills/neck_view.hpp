// Neck_* and View_* skills: keep the ball fresh and sweep the field. The neck is relative to
// the body, so the skill takes the body angle the cycle's body command will produce.
#pragma once

#include <optional>

#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::skills {

// Body direction after this cycle's body command (a turn changes it; others keep it).
double bodyAfter(const WorldView& w, const std::optional<BodyCommand>& body);

// Neck_TurnToPoint: face `point` if the neck range allows it (else the nearest reachable).
core::cmd::TurnNeck neckToPoint(const WorldView& w, double body_after_rad, const Vec2& point);

// Neck_ScanField / Neck_TurnToBallOrScan: look at the ball when its estimate is older than
// `ball_max_age` cycles or it is nearer than `look_within_m`, otherwise sweep the neck
// between its limits, one view width per see (a see every `see_period_cycles`).
core::cmd::TurnNeck neckScan(const WorldView& w, double body_after_rad, int ball_max_age = 2,
                             int see_period_cycles = 2, double look_within_m = 15.0);

// Neck angle (relative to the body) after this cycle's turn_neck, within the neck's range.
double neckAfter(const WorldView& w, const core::cmd::TurnNeck& neck);

// change_focus that puts the focus point where `point` will be at the next see, seen from
// where we will be then (body and neck after this cycle's commands): a see's distance noise
// on an object halves as it nears the focus point (reference 2.4). The direction stays
// within the view's half angle, as the server bounds it; nothing when no change is needed.
std::optional<core::cmd::ChangeFocus> focusOn(const WorldView& w, double body_after_rad,
                                              double neck_after_rad, double view_half_rad,
                                              const Vec2& point);

// View_Normal: the 120 degree view in synch-see mode (see every second cycle); wide (180,
// every third) when the ball is known to be further than `wide_beyond_m` (0: never), where
// the field matters more than the ball's freshness.
core::cmd::ViewWidth viewFor(const WorldView& w, double wide_beyond_m);

// change_view to `want`, or nothing when the view (the last sense_body's) is that already.
std::optional<core::cmd::ChangeView> changeViewTo(core::cmd::ViewWidth want, core::msg::ViewWidth now);

// Cycles between two sees in synch-see mode: narrow 1, normal 2, wide 3.
int seePeriodCycles(core::msg::ViewWidth width);

}  // namespace fuzzball::skills
