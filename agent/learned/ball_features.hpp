// The candidates of each activity and the crisp state variables that describe them
// (thesis 3.5.2), computed from the team-frame WorldView:
//   pass    each visible teammate (not the goalie) whose pass (to him, or through ahead of
//           him) the team's evaluator finds safe, on a clear line: opponents in a 45-degree
//           cone to the target, distance to it, its x minus ours;
//   dribble 8 directions 45 degrees apart starting with -y: opponents in a 45-degree cone
//           to the point 10 m away, angle between the direction and the path to the goal
//           (then, with dribble.field_position, the ball's x; with dribble.pressure, the
//           distance from the ball to the nearest opponent);
//   shoot   7 points on the back of the goal (y = 0, 2, -2, 4, -4, 6, -6): opponents in a
//           15-degree cone to the point, |y of the point - y of their goalie|, distance.
// Pure functions with no allocation once the output vectors have grown.
#pragma once

#include <array>
#include <vector>

#include "agent/learned/learning_config.hpp"
#include "core/geometry.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::agent::learned {

inline constexpr int kDribbleDirections = 8;
inline constexpr int kShootPoints = 7;
inline constexpr int kPassActions = 10;  // |A| for pass: the ten field-player teammates

struct Candidate {
    int id = 0;             // pass: receiver unum; dribble: direction 0..7; shoot: point y (m)
    std::size_t action = 0; // which of the activity's |A| actions: pass unum - 2, else the index
    core::Vec2 target{0.0, 0.0};
    double dir_rad = 0.0;   // direction from the ball to the target
    double end_speed = -1;  // pass: arrival speed the evaluator chose (< 0: the skill's)
    std::array<double, 4> crisp{0.0, 0.0, 0.0, 0.0};  // the state variables, in the order above
};

// Direction of dribble candidate i: -90 degrees (the -y direction) + i * 45 degrees.
double dribbleDirection(int i);
// Shoot point i's y: 0, +s, -s, +2s, -2s, +3s, -3s.
double shootPointY(int i, double spacing_m);

// Opponents inside the cone of full opening cone_rad from `from` toward `to`, no farther
// from `from` than |to - from| + beyond_m.
int coneCount(const skills::WorldView& w, const core::Vec2& from, const core::Vec2& to,
              double cone_rad, double beyond_m);
// No opponent within clearance_m of the segment from -> to.
bool clearLine(const skills::WorldView& w, const core::Vec2& from, const core::Vec2& to,
               double clearance_m);

// One candidate and its state variables: the pass to receiver `unum` aimed at `target`, the
// dribble in direction `dir` learned as direction `index`, the shot at `point` learned as
// point `index`. The candidate sets below are made of these; the learned decision also makes
// one for the if-else decision's own kick when no candidate is near it.
Candidate passCandidate(const skills::WorldView& w, const PassConfig& c, int unum, const core::Vec2& target,
                        double end_speed);
Candidate dribbleCandidate(const skills::WorldView& w, const DribbleConfig& c, double dir, int index);
Candidate shotCandidate(const skills::WorldView& w, const ShootConfig& c, const core::Vec2& point, int index);
// The dribble direction (0..7) and shot point (0..6) nearest to a direction or a goal-line y.
int nearestDribbleIndex(double dir);
int nearestShootIndex(double y, double spacing_m);

void passCandidates(const skills::WorldView& w, const PassConfig& c, const skills::OptionParams& team,
                    std::vector<Candidate>& out);
void dribbleCandidates(const skills::WorldView& w, const DribbleConfig& c,
                       std::vector<Candidate>& out);
void shootCandidates(const skills::WorldView& w, const ShootConfig& c, std::vector<Candidate>& out);

}  // namespace fuzzball::agent::learned
