// The formation (config/formation.yaml): each field player's zone of responsibility and
// kick-off spot, the positioning FLC's label breakpoints and posture offsets, and the
// positioning rule that combines them (FLC offset from the zone centre, pulled toward the
// ball's y, kept inside the zone and onside, covering an opponent who enters the zone).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "agent/positioning_flc.hpp"
#include "core/geometry.hpp"
#include "core/result.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::agent {

using core::Vec2;

struct Zone {
    Vec2 centre{0.0, 0.0};
    double half_length = 10.0;  // along x
    double half_width = 10.0;   // along y
    bool contains(const Vec2& p) const {
        return std::abs(p.x() - centre.x()) <= half_length &&
               std::abs(p.y() - centre.y()) <= half_width;
    }
};

enum class Role { Goalie, Defender, Midfielder, Forward };

struct FormationSlot {
    int unum = 0;
    Role role = Role::Midfielder;
    Zone zone;
    Vec2 kickoff{0.0, 0.0};  // team frame, own half, for before_kick_off / after a goal
};

struct Formation {
    enum class AgentInput { Current, Home };
    FieldLabels ball_labels;
    FieldLabels agent_labels;
    PostureOffsets offsets;
    AgentInput agent_input = AgentInput::Current;
    double ball_y_attraction = 0.25;
    double cover_distance_m = 1.5;
    double cover_max_age_cycles = 10;
    double onside_margin_m = 1.0;
    double mark_ball_side_share = 0.3;  // marking point: share turned from goal-side to ball-side
    double mark_zone_margin_m = 4.0;    // a player marks opponents this far outside its zone too
    double spacing_m = 4.0;             // no two teammates' targets closer than this
    // Getting open while we have the ball (agent/get_open.hpp): within open_max_ball_dist_m
    // of the ball a player moves his point by up to open_radius_m (0: never) to the spot a
    // pass reaches with the widest margin (capped at open_margin_cap_cycles), worth
    // open_forward_per_m for each metre forward and costing open_cost_per_m for each metre
    // away from the formation point.
    double open_radius_m = 0.0;
    double open_max_ball_dist_m = 30.0;
    int open_margin_cap_cycles = 5;
    double open_forward_per_m = 0.1;
    double open_cost_per_m = 0.2;
    // Defensive line (defenders without the ball): x of the line is the ball's x minus
    // line_behind_ball_m, kept within [line_min_x, line_max_x].
    double line_behind_ball_m = 14.0;
    double line_min_x = -44.0;
    double line_max_x = -8.0;
    // A ball deeper than that: the line (and everyone) drops to goal_side_of_ball_m goal-side
    // of the ball, down to deepest_line_x; a line upfield of the ball defends nothing.
    double goal_side_of_ball_m = 2.0;
    double deepest_line_x = -48.0;
    // The ball not ours: midfielders stay at least this far goal-side of the ball (x), and
    // forwards no further than this ahead of it, so the team defends as one block.
    double midfield_behind_ball_m = 3.0;
    // A defender marks an opponent this near our goal (m) tightly, out of the line if need be:
    // a shooter there must never be free.
    double tight_mark_goal_dist_m = 25.0;
    double forward_ahead_of_ball_m = 15.0;
    std::array<FormationSlot, 12> slots{};  // by unum (index 0 unused)

    const FormationSlot& slot(int unum) const { return slots[std::clamp(unum, 1, 11)]; }
    PositioningFlc flc() const { return PositioningFlc(ball_labels, agent_labels, offsets); }
};

// Reads and validates the file: every error names the file and the key.
core::Result<Formation> loadFormation(const std::string& path);

std::string_view roleName(Role r);

// The x of the defensive line while the ball is not ours (team frame).
double defensiveLineX(const Formation& f, double ball_x);

// Where a field player stands in open play. `offside_x` is the team-frame offside line
// (nothing: ignore offside); `ball_ours` turns off covering (we attack).
struct PositionTarget {
    Vec2 point{0.0, 0.0};
    bool covering = false;
    double flc_offset_m = 0.0;
};
PositionTarget positionTarget(const Formation& f, const PositioningFlc& flc,
                              const skills::WorldView& w, std::optional<double> offside_x,
                              bool ball_ours);

}  // namespace fuzzball::agent
