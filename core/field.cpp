// The landmark table (reference section 8; order as rcssserver sends them).
#include "core/field.hpp"

#include <string>

namespace fuzzball::core::field {

std::array<Landmark, kLandmarkCount> landmarks(double goal_width) {
    const double g = goal_width / 2.0;
    const double x = kHalfLength, y = kHalfWidth, p = kHalfLength - kPenaltyAreaLength;
    const double py = kPenaltyAreaHalfWidth, o = kFlagLineOffset;
    return {{
        {"f c", {0, 0}, false},
        {"f c t", {0, -y}, false},
        {"f c b", {0, y}, false},
        {"f r t", {x, -y}, false},
        {"f r b", {x, y}, false},
        {"f l t", {-x, -y}, false},
        {"f l b", {-x, y}, false},
        {"f g r b", {x, g}, false},
        {"g r", {x, 0}, true},
        {"f g r t", {x, -g}, false},
        {"f g l b", {-x, g}, false},
        {"g l", {-x, 0}, true},
        {"f g l t", {-x, -g}, false},
        {"f p r b", {p, py}, false},
        {"f p r c", {p, 0}, false},
        {"f p r t", {p, -py}, false},
        {"f p l b", {-p, py}, false},
        {"f p l c", {-p, 0}, false},
        {"f p l t", {-p, -py}, false},
        {"f t 0", {0, -y - o}, false},
        {"f t r 10", {10, -y - o}, false},
        {"f t r 20", {20, -y - o}, false},
        {"f t r 30", {30, -y - o}, false},
        {"f t r 40", {40, -y - o}, false},
        {"f t r 50", {50, -y - o}, false},
        {"f t l 10", {-10, -y - o}, false},
        {"f t l 20", {-20, -y - o}, false},
        {"f t l 30", {-30, -y - o}, false},
        {"f t l 40", {-40, -y - o}, false},
        {"f t l 50", {-50, -y - o}, false},
        {"f b 0", {0, y + o}, false},
        {"f b r 10", {10, y + o}, false},
        {"f b r 20", {20, y + o}, false},
        {"f b r 30", {30, y + o}, false},
        {"f b r 40", {40, y + o}, false},
        {"f b r 50", {50, y + o}, false},
        {"f b l 10", {-10, y + o}, false},
        {"f b l 20", {-20, y + o}, false},
        {"f b l 30", {-30, y + o}, false},
        {"f b l 40", {-40, y + o}, false},
        {"f b l 50", {-50, y + o}, false},
        {"f r 0", {x + o, 0}, false},
        {"f r t 10", {x + o, -10}, false},
        {"f r t 20", {x + o, -20}, false},
        {"f r t 30", {x + o, -30}, false},
        {"f r b 10", {x + o, 10}, false},
        {"f r b 20", {x + o, 20}, false},
        {"f r b 30", {x + o, 30}, false},
        {"f l 0", {-x - o, 0}, false},
        {"f l t 10", {-x - o, -10}, false},
        {"f l t 20", {-x - o, -20}, false},
        {"f l t 30", {-x - o, -30}, false},
        {"f l b 10", {-x - o, 10}, false},
        {"f l b 20", {-x - o, 20}, false},
        {"f l b 30", {-x - o, 30}, false},
    }};
}

int landmarkIndex(std::string_view name) {
    static const auto table = landmarks();
    for (int i = 0; i < kLandmarkCount; ++i) {
        if (table[i].name == name) return i;
    }
    return -1;
}

}  // namespace fuzzball::core::field
