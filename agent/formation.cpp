// See formation.hpp.
#include "agent/formation.hpp"

#include <algorithm>

#include "agent/marking.hpp"
#include "agent/yaml_reader.hpp"
#include "core/field.hpp"

namespace fuzzball::agent {

namespace {

void readLabels(YamlReader& r, const YAML::Node& parent, const std::string& path,
                const std::string& key, FieldLabels& l) {
    const YAML::Node n = r.child(parent, path, key);
    if (!n.IsDefined()) return;
    const std::string p = joinKey(path, key);
    r.onlyKeys(n, p, {"near_our_goal", "mid_field", "near_their_goal"});
    auto seq = [&](const std::string& k, double* out, size_t count) {
        const YAML::Node s = r.child(n, p, k);
        if (!s.IsDefined()) return;
        if (!s.IsSequence() || s.size() != count) {
            r.fail(joinKey(p, k), "expected a list of " + std::to_string(count) + " numbers");
            return;
        }
        for (size_t i = 0; i < count; ++i) {
            try {
                out[i] = s[i].as<double>();
            } catch (const YAML::Exception&) {
                r.fail(joinKey(p, k), "expected numbers");
                return;
            }
            if (i > 0 && out[i] <= out[i - 1]) {
                r.fail(joinKey(p, k), "breakpoints must increase");
                return;
            }
        }
    };
    seq("near_our_goal", l.near_our_goal.data(), 2);
    seq("mid_field", l.mid_field.data(), 3);
    seq("near_their_goal", l.near_their_goal.data(), 2);
}

void readPoint(YamlReader& r, const YAML::Node& parent, const std::string& path,
               const std::string& key, Vec2& p) {
    const YAML::Node n = r.child(parent, path, key);
    if (!n.IsDefined()) return;
    const std::string k = joinKey(path, key);
    r.onlyKeys(n, k, {"x", "y"});
    double x = p.x(), y = p.y();
    r.number(n, k, "x", x, -core::field::kHalfLength, core::field::kHalfLength, true);
    r.number(n, k, "y", y, -core::field::kHalfWidth, core::field::kHalfWidth, true);
    p = Vec2(x, y);
}

void readPositioning(YamlReader& r, const YAML::Node& root, Formation& f) {
    const YAML::Node pos = r.child(root, "", "positioning");
    r.onlyKeys(pos, "positioning",
               {"ball_y_attraction", "cover_distance_m", "cover_max_age_cycles", "onside_margin_m",
                "mark_ball_side_share", "mark_zone_margin_m", "spacing_m", "open_radius_m",
                "open_max_ball_dist_m", "open_margin_cap_cycles", "open_forward_per_m",
                "open_cost_per_m"});
    r.number(pos, "positioning", "ball_y_attraction", f.ball_y_attraction, 0.0, 1.0, true);
    r.number(pos, "positioning", "cover_distance_m", f.cover_distance_m, 0.0, 10.0, true);
    r.number(pos, "positioning", "cover_max_age_cycles", f.cover_max_age_cycles, 0.0, 100.0);
    r.number(pos, "positioning", "onside_margin_m", f.onside_margin_m, 0.0, 10.0);
    r.number(pos, "positioning", "mark_ball_side_share", f.mark_ball_side_share, 0.0, 1.0);
    r.number(pos, "positioning", "mark_zone_margin_m", f.mark_zone_margin_m, 0.0, 30.0);
    r.number(pos, "positioning", "spacing_m", f.spacing_m, 0.0, 20.0);
    r.number(pos, "positioning", "open_radius_m", f.open_radius_m, 0.0, 20.0);
    r.number(pos, "positioning", "open_max_ball_dist_m", f.open_max_ball_dist_m, 0.0, 120.0);
    r.integer(pos, "positioning", "open_margin_cap_cycles", f.open_margin_cap_cycles, 0, 50);
    r.number(pos, "positioning", "open_forward_per_m", f.open_forward_per_m, 0.0, 10.0);
    r.number(pos, "positioning", "open_cost_per_m", f.open_cost_per_m, 0.0, 10.0);
}

}  // namespace

std::string_view roleName(Role r) {
    switch (r) {
        case Role::Goalie: return "goalie";
        case Role::Defender: return "defender";
        case Role::Midfielder: return "midfielder";
        case Role::Forward: return "forward";
    }
    return "?";
}

core::Result<Formation> loadFormation(const std::string& path) {
    YamlReader r(path);
    YAML::Node root;
    if (!r.load(root)) return r.error();
    Formation f;
    r.onlyKeys(root, "", {"flc", "positioning", "defence", "players"});

    const YAML::Node flc = r.child(root, "", "flc");
    r.onlyKeys(flc, "flc", {"ball_labels", "agent_labels", "agent_input", "posture_offsets_m"});
    readLabels(r, flc, "flc", "ball_labels", f.ball_labels);
    readLabels(r, flc, "flc", "agent_labels", f.agent_labels);
    std::string input = "current";
    r.text(flc, "flc", "agent_input", input, {"current", "home"});
    f.agent_input = input == "home" ? Formation::AgentInput::Home : Formation::AgentInput::Current;
    const YAML::Node po = r.child(flc, "flc", "posture_offsets_m");
    if (po.IsDefined()) {
        const char* names[5] = {"more_defensive", "less_defensive", "neutral", "less_offensive",
                                "more_offensive"};
        r.onlyKeys(po, "flc.posture_offsets_m",
                   {names[0], names[1], names[2], names[3], names[4]});
        for (int i = 0; i < 5; ++i)
            r.number(po, "flc.posture_offsets_m", names[i], f.offsets.x_m[i], -50.0, 50.0, true);
        for (int i = 1; i < 5; ++i)
            if (f.offsets.x_m[i] < f.offsets.x_m[i - 1])
                r.fail("flc.posture_offsets_m", "offsets must not decrease from more_defensive "
                                                "to more_offensive");
    }

    readPositioning(r, root, f);
    const YAML::Node def = r.child(root, "", "defence");
    r.onlyKeys(def, "defence", {"line_behind_ball_m", "line_min_x", "line_max_x",
                                "midfield_behind_ball_m", "forward_ahead_of_ball_m",
                                "tight_mark_goal_dist_m", "goal_side_of_ball_m", "deepest_line_x"});
    r.number(def, "defence", "tight_mark_goal_dist_m", f.tight_mark_goal_dist_m, 0.0, 120.0);
    r.number(def, "defence", "midfield_behind_ball_m", f.midfield_behind_ball_m, -30.0, 60.0);
    r.number(def, "defence", "forward_ahead_of_ball_m", f.forward_ahead_of_ball_m, -30.0, 100.0);
    r.number(def, "defence", "line_behind_ball_m", f.line_behind_ball_m, 0.0, 60.0);
    r.number(def, "defence", "line_min_x", f.line_min_x, -52.0, 0.0);
    r.number(def, "defence", "line_max_x", f.line_max_x, -52.0, 52.0);
    r.number(def, "defence", "goal_side_of_ball_m", f.goal_side_of_ball_m, 0.0, 20.0);
    r.number(def, "defence", "deepest_line_x", f.deepest_line_x, -52.0, 0.0);
    if (f.line_max_x < f.line_min_x) r.fail("defence.line_max_x", "must not be below line_min_x");
    if (f.deepest_line_x > f.line_min_x) r.fail("defence.deepest_line_x", "must not be above line_min_x");

    const YAML::Node players = r.child(root, "", "players");
    for (int unum = 2; unum <= 11; ++unum) {
        const std::string key = std::to_string(unum);
        const YAML::Node p = r.child(players, "players", key);
        if (!p.IsDefined()) continue;
        const std::string pk = "players." + key;
        r.onlyKeys(p, pk, {"role", "zone", "kickoff"});
        FormationSlot& s = f.slots[unum];
        s.unum = unum;
        std::string role = "midfielder";
        r.text(p, pk, "role", role, {"defender", "midfielder", "forward"}, true);
        s.role = role == "defender" ? Role::Defender
                 : role == "forward" ? Role::Forward
                                     : Role::Midfielder;
        const YAML::Node z = r.child(p, pk, "zone");
        if (z.IsDefined()) {
            const std::string zk = pk + ".zone";
            r.onlyKeys(z, zk, {"x", "y", "half_length", "half_width"});
            double x = 0, y = 0;
            r.number(z, zk, "x", x, -core::field::kHalfLength, core::field::kHalfLength, true);
            r.number(z, zk, "y", y, -core::field::kHalfWidth, core::field::kHalfWidth, true);
            s.zone.centre = Vec2(x, y);
            r.number(z, zk, "half_length", s.zone.half_length, 0.0, 60.0, true);
            r.number(z, zk, "half_width", s.zone.half_width, 0.0, 40.0, true);
        }
        readPoint(r, p, pk, "kickoff", s.kickoff);
        if (s.kickoff.x() > -0.3)
            r.fail(pk + ".kickoff.x", "must be in our half (x <= -0.3) before kick-off");
    }
    f.slots[1].unum = 1;
    f.slots[1].role = Role::Goalie;
    f.slots[1].zone.centre = Vec2(-50.0, 0.0);
    f.slots[1].kickoff = Vec2(-50.0, 0.0);
    if (!r.ok()) return r.error();
    return f;
}

double defensiveLineX(const Formation& f, double ball_x) {
    const double line = std::clamp(ball_x - f.line_behind_ball_m, f.line_min_x, f.line_max_x);
    return std::min(line, std::max(ball_x - f.goal_side_of_ball_m, f.deepest_line_x));
}

PositionTarget positionTarget(const Formation& f, const PositioningFlc& flc,
                              const skills::WorldView& w, std::optional<double> offside_x,
                              bool ball_ours) {
    const FormationSlot& slot = f.slot(w.unum);
    const Zone& z = slot.zone;
    PositionTarget out;
    const double agent_x = f.agent_input == Formation::AgentInput::Home ? z.centre.x() : w.self.pos.x();
    const Vec2 ball = w.ball.known ? w.ball.pos : Vec2(0.0, 0.0);
    out.flc_offset_m = flc.offset(ball.x(), agent_x);
    Vec2 p(z.centre.x() + out.flc_offset_m,
           z.centre.y() + f.ball_y_attraction * (ball.y() - z.centre.y()));
    p.x() = std::clamp(p.x(), z.centre.x() - z.half_length, z.centre.x() + z.half_length);
    p.y() = std::clamp(p.y(), z.centre.y() - z.half_width, z.centre.y() + z.half_width);

    if (!ball_ours) {
        // Defenders hold one line and the rest defend behind the ball; the marked opponent
        // (one marker each) pulls the target to him, a defender leaving the line only for an
        // opponent near our goal.
        const double line = defensiveLineX(f, ball.x());
        if (slot.role == Role::Defender) p.x() = line;
        if (slot.role == Role::Midfielder) p.x() = std::min(p.x(), ball.x() - f.midfield_behind_ball_m);
        if (slot.role == Role::Forward) p.x() = std::min(p.x(), ball.x() + f.forward_ahead_of_ball_m);
        p.x() = std::max(p.x(), line);
        if (const auto mark = assignedMark(f, w)) {
            const Vec2 opp = w.opponents[*mark].pos;
            p = markPoint(f, opp, ball);
            const bool tight = (opp - skills::WorldView::ourGoal()).norm() < f.tight_mark_goal_dist_m;
            if (slot.role == Role::Defender && !tight) p.x() = std::min(p.x(), line);
            out.covering = true;
        }
    }
    p = keepSpacing(f, w, p);
    if (offside_x) p.x() = std::min(p.x(), *offside_x - f.onside_margin_m);
    p.x() = std::clamp(p.x(), -core::field::kHalfLength + 1.0, core::field::kHalfLength - 1.0);
    p.y() = std::clamp(p.y(), -core::field::kHalfWidth + 1.0, core::field::kHalfWidth - 1.0);
    out.point = p;
    return out;
}

}  // namespace fuzzball::agent
