// Small value types shared by several server messages (sides, view modes, the arm state of
// sense_body and fullstate). Units are the message's own: degrees and metres, named so.
#pragma once

#include <optional>
#include <string_view>

#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

// A team's side. Neutral is the server's "neither" (no touch yet, a drop ball, the rcg's "n");
// messages only ever carry Left or Right.
enum class Side : char { Left = 'l', Right = 'r', Neutral = 'n' };
enum class ViewQuality { High, Low };
enum class ViewWidth { Narrow, Normal, Wide };

std::optional<Side> sideFromText(std::string_view t);  // "l" / "r"
std::optional<ViewQuality> viewQualityFromText(std::string_view t);
std::optional<ViewWidth> viewWidthFromText(std::string_view t);
std::string_view sideText(Side s);  // "l" / "r" / "n"

// The other team's side; Neutral stays Neutral.
constexpr Side opposite(Side s) {
    return s == Side::Left ? Side::Right : s == Side::Right ? Side::Left : Side::Neutral;
}
// +1 left, -1 right, 0 neutral: the left team attacks towards +x, so x * sign(side) is "forward".
constexpr int sign(Side s) { return s == Side::Left ? 1 : s == Side::Right ? -1 : 0; }
std::string_view viewQualityText(ViewQuality q);
std::string_view viewWidthText(ViewWidth w);

// `(arm (movable C) (expires C) (target DIST DIR) (count N))` of sense_body and fullstate.
struct ArmState {
    int movable_cycles = 0;   // cycles until a new pointto is allowed
    int expires_cycles = 0;   // cycles until the pointing ends
    double target_dist_m = 0.0;
    double target_dir_deg = 0.0;  // relative to the head
    int count = 0;
};

Result<ArmState> parseArm(const Sexp& arm, std::string_view context);

}  // namespace fuzzball::core::msg
