// Field geometry of rcssserver 19 (reference section 8): pitch, areas, goals, and the 55
// landmarks in the order they appear in `see` messages.
#pragma once

#include <array>
#include <string_view>

#include "core/geometry.hpp"

namespace fuzzball::core::field {

constexpr double kLength = 105.0;
constexpr double kWidth = 68.0;
constexpr double kHalfLength = kLength / 2.0;   // 52.5
constexpr double kHalfWidth = kWidth / 2.0;     // 34
constexpr double kMargin = 5.0;                 // players are kept inside the pitch + 5 m
constexpr double kCenterCircleRadius = 9.15;
constexpr double kPenaltyAreaLength = 16.5;
constexpr double kPenaltyAreaHalfWidth = 20.16;
constexpr double kGoalAreaLength = 5.5;
constexpr double kGoalAreaHalfWidth = 9.16;
constexpr double kGoalDepth = 2.44;
constexpr double kPenaltySpotDist = 11.0;
constexpr double kCornerArcRadius = 1.0;
constexpr double kGoalPostRadius = 0.06;
constexpr double kFlagLineOffset = 5.0;  // the outer flags stand 5 m outside the lines

// In our penalty area (team frame: our goal at x = -52.5), shrunk by `margin` (m) on the
// field sides (negative: grown); up to 1 m behind the goal line counts.
inline bool inOurPenaltyArea(const Vec2& p, double margin = 0.0) {
    return p.x() <= -kHalfLength + kPenaltyAreaLength - margin && p.x() >= -kHalfLength - 1.0 &&
           std::abs(p.y()) <= kPenaltyAreaHalfWidth - margin;
}

enum class LineId { Left, Right, Top, Bottom };

struct Landmark {
    std::string_view name;  // as in see messages, e.g. "f p r t" for (f p r t)
    Vec2 pos;
    bool is_goal;  // (g l) / (g r): reported with the close name (G) rather than (F)
};

constexpr int kLandmarkCount = 55;

// The 55 landmarks in `see` order. `goal_width` moves the goal-post flags (f g . .).
std::array<Landmark, kLandmarkCount> landmarks(double goal_width = 14.02);

// Index of a landmark by its name ("f c", "g r", ...), or -1.
int landmarkIndex(std::string_view name);

}  // namespace fuzzball::core::field
