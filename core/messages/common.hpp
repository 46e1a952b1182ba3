// Small value types shared by several server messages (sides, view modes, the arm state of
// sense_body and fullstate). Units are the message's own: degrees and metres, named so.
#pragma once

#include <optional>
#include <string_view>

#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

enum class Side : char { Left = 'l', Right = 'r' };
enum class ViewQuality { High, Low };
enum class ViewWidth { Narrow, Normal, Wide };

std::optional<Side> sideFromText(std::string_view t);  // "l" / "r"
std::optional<ViewQuality> viewQualityFromText(std::string_view t);
std::optional<ViewWidth> viewWidthFromText(std::string_view t);
std::string_view sideText(Side s);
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
