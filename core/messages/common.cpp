// Shared message value types; see common.hpp.
#include "core/messages/common.hpp"

#include <string>

#include "core/messages/list_reader.hpp"

namespace fuzzball::core::msg {

std::optional<Side> sideFromText(std::string_view t) {
    if (t == "l") return Side::Left;
    if (t == "r") return Side::Right;
    return std::nullopt;
}

std::optional<ViewQuality> viewQualityFromText(std::string_view t) {
    if (t == "high") return ViewQuality::High;
    if (t == "low") return ViewQuality::Low;
    return std::nullopt;
}

std::optional<ViewWidth> viewWidthFromText(std::string_view t) {
    if (t == "narrow") return ViewWidth::Narrow;
    if (t == "normal") return ViewWidth::Normal;
    if (t == "wide") return ViewWidth::Wide;
    return std::nullopt;
}

std::string_view sideText(Side s) {
    return s == Side::Left ? "l" : s == Side::Right ? "r" : "n";
}

std::string_view viewQualityText(ViewQuality q) { return q == ViewQuality::High ? "high" : "low"; }

std::string_view viewWidthText(ViewWidth w) {
    switch (w) {
        case ViewWidth::Narrow: return "narrow";
        case ViewWidth::Normal: return "normal";
        case ViewWidth::Wide: return "wide";
    }
    return "";
}

Result<ArmState> parseArm(const Sexp& arm, std::string_view context) {
    ArmState a;
    ListReader r(arm, context);
    if (arm.head() != "arm") return r.error(arm, "expected (arm ...), got");
    r.skip();
    FUZZBALL_TRY_ASSIGN(a.movable_cycles, r.intEntry("movable"));
    FUZZBALL_TRY_ASSIGN(a.expires_cycles, r.intEntry("expires"));
    FUZZBALL_TRY(target, r.sublist("target"));
    FUZZBALL_TRY_ASSIGN(a.target_dist_m, target.number("arm target distance"));
    FUZZBALL_TRY_ASSIGN(a.target_dir_deg, target.number("arm target direction"));
    FUZZBALL_CHECK(target.finish());
    FUZZBALL_TRY_ASSIGN(a.count, r.intEntry("count"));
    FUZZBALL_CHECK(r.finish());
    return a;
}

}  // namespace fuzzball::core::msg
