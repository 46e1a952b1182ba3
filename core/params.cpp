// Reflection tables and (de)serialisation of the parameter types; see params.hpp.
#include "core/params.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/number_format.hpp"

namespace fuzzball::core {

namespace {

template <class S>
using FieldPtr = std::variant<bool S::*, int S::*, double S::*, std::string S::*>;

template <class S>
struct Field {
    ParamInfo info;
    FieldPtr<S> ptr;
};

const std::vector<Field<ServerParams>>& serverFields() {
    static const std::vector<Field<ServerParams>> fields = [] {
        std::vector<Field<ServerParams>> f{
#define FUZZBALL_X(kind, name, def, ver) \
    {{#name, ParamKind::kind, ver}, FieldPtr<ServerParams>(&ServerParams::name)},
            FUZZBALL_SERVER_PARAMS(FUZZBALL_X)
#undef FUZZBALL_X
        };
        std::sort(f.begin(), f.end(), [](auto& a, auto& b) { return a.info.name < b.info.name; });
        return f;
    }();
    return fields;
}

const std::vector<Field<PlayerParams>>& playerFields() {
    static const std::vector<Field<PlayerParams>> fields = [] {
        std::vector<Field<PlayerParams>> f{
#define FUZZBALL_X(kind, name, def, ver) \
    {{#name, ParamKind::kind, ver}, FieldPtr<PlayerParams>(&PlayerParams::name)},
            FUZZBALL_PLAYER_PARAMS(FUZZBALL_X)
#undef FUZZBALL_X
        };
        std::sort(f.begin(), f.end(), [](auto& a, auto& b) { return a.info.name < b.info.name; });
        return f;
    }();
    return fields;
}

template <class S>
const Field<S>* lookup(const std::vector<Field<S>>& fields, std::string_view name) {
    auto it = std::lower_bound(fields.begin(), fields.end(), name,
                               [](const Field<S>& f, std::string_view n) { return f.info.name < n; });
    return (it != fields.end() && it->info.name == name) ? &*it : nullptr;
}

std::string_view unquote(std::string_view v) {
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return v.substr(1, v.size() - 2);
    return v;
}

template <class S>
Result<bool> setField(S& s, const Field<S>& f, std::string_view value) {
    const std::string name(f.info.name);
    auto bad = [&](const char* what) {
        return makeError("parameter '" + name + "': " + what + ", got '" + std::string(value) + "'");
    };
    if (auto p = std::get_if<std::string S::*>(&f.ptr)) {
        s.*(*p) = std::string(unquote(value));
        return true;
    }
    if (auto p = std::get_if<bool S::*>(&f.ptr)) {
        if (value == "1" || value == "true" || value == "on") {
            s.*(*p) = true;
        } else if (value == "0" || value == "false" || value == "off") {
            s.*(*p) = false;
        } else {
            return bad("expected a boolean (0/1/true/false)");
        }
        return true;
    }
    const auto num = parseNumber(value);
    if (!num) return bad("expected a finite number");
    if (auto p = std::get_if<int S::*>(&f.ptr)) {
        // Range first: casting 3e36 to an integer is undefined behaviour (found by fuzzing).
        if (std::abs(*num) > 2.0e9 || *num != std::trunc(*num)) {
            return bad("expected an integer");
        }
        s.*(*p) = static_cast<int>(*num);
        return true;
    }
    s.*(std::get<double S::*>(f.ptr)) = *num;
    return true;
}

template <class S>
void appendValue(std::string& out, const S& s, const Field<S>& f) {
    std::visit(
        [&](auto ptr) {
            using T = std::decay_t<decltype(s.*ptr)>;
            if constexpr (std::is_same_v<T, std::string>) {
                out += '"';
                out += s.*ptr;
                out += '"';
            } else if constexpr (std::is_same_v<T, bool>) {
                out += (s.*ptr) ? '1' : '0';
            } else {
                appendNumber(out, static_cast<double>(s.*ptr));
            }
        },
        f.ptr);
}

template <class S>
Result<S> parseParamMessage(const Sexp& msg, std::string_view head,
                            const std::vector<Field<S>>& fields) {
    if (msg.head() != head) return makeError("expected (" + std::string(head) + " ...)", msg.offset());
    S s;
    bool first = true;
    for (Sexp item : msg) {
        if (first) {
            first = false;
            continue;
        }
        if (!item.isList() || item.size() != 2 || !item[0].isAtom()) {
            return makeError("malformed entry in " + std::string(head), item.offset());
        }
        const Field<S>* f = lookup(fields, item[0].text());
        if (!f) continue;  // a newer server's parameter: not an error
        const Sexp v = item[1];
        std::string_view text = v.isString() ? v.source() : v.text();
        auto r = setField(s, *f, text);
        if (!r) return makeError(r.error().message, v.offset());
    }
    return s;
}

// The v19 player_type fields, in message order.
struct TypeField {
    std::string_view name;
    double PlayerType::*ptr;
    int version = 0;  // sent to clients of this protocol and later (rcssserver's HeteroPlayer)
};

const std::vector<TypeField>& typeFields() {
    static const std::vector<TypeField> f{
        {"player_speed_max", &PlayerType::player_speed_max},
        {"stamina_inc_max", &PlayerType::stamina_inc_max},
        {"player_decay", &PlayerType::player_decay},
        {"inertia_moment", &PlayerType::inertia_moment},
        {"dash_power_rate", &PlayerType::dash_power_rate},
        {"player_size", &PlayerType::player_size},
        {"kickable_margin", &PlayerType::kickable_margin},
        {"kick_rand", &PlayerType::kick_rand},
        {"extra_stamina", &PlayerType::extra_stamina},
        {"effort_max", &PlayerType::effort_max},
        {"effort_min", &PlayerType::effort_min},
        {"kick_power_rate", &PlayerType::kick_power_rate},
        {"foul_detect_probability", &PlayerType::foul_detect_probability},
        {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch},
        {"unum_far_length", &PlayerType::unum_far_length, 18},
        {"unum_too_far_length", &PlayerType::unum_too_far_length, 18},
        {"team_far_length", &PlayerType::team_far_length, 18},
        {"team_too_far_length", &PlayerType::team_too_far_length, 18},
        {"player_max_observation_length", &PlayerType::player_max_observation_length, 18},
        {"ball_vel_far_length", &PlayerType::ball_vel_far_length, 18},
        {"ball_vel_too_far_length", &PlayerType::ball_vel_too_far_length, 18},
        {"ball_max_observation_length", &PlayerType::ball_max_observation_length, 18},
        {"flag_chg_far_length", &PlayerType::flag_chg_far_length, 18},
        {"flag_chg_too_far_length", &PlayerType::flag_chg_too_far_length, 18},
        {"flag_max_observation_length", &PlayerType::flag_max_observation_length, 18},
        {"dist_noise_rate", &PlayerType::dist_noise_rate, 19},
        {"focus_dist_noise_rate", &PlayerType::focus_dist_noise_rate, 19},
        {"land_dist_noise_rate", &PlayerType::land_dist_noise_rate, 19},
        {"land_focus_dist_noise_rate", &PlayerType::land_focus_dist_noise_rate, 19},
    };
    return f;
}

template <class S>
std::vector<ParamInfo> infos(const std::vector<Field<S>>& fields) {
    std::vector<ParamInfo> v;
    v.reserve(fields.size());
    for (auto& f : fields) v.push_back(f.info);
    return v;
}

}  // namespace

PlayerType defaultPlayerType(const ServerParams& sp) {
    PlayerType t;
    t.id = 0;
    t.player_speed_max = sp.player_speed_max;
    t.stamina_inc_max = sp.stamina_inc_max;
    t.player_decay = sp.player_decay;
    t.inertia_moment = sp.inertia_moment;
    t.dash_power_rate = sp.dash_power_rate;
    t.player_size = sp.player_size;
    t.kickable_margin = sp.kickable_margin;
    t.kick_rand = sp.kick_rand;
    t.extra_stamina = sp.extra_stamina;
    t.effort_max = sp.effort_init;
    t.effort_min = sp.effort_min;
    t.kick_power_rate = sp.kick_power_rate;
    t.foul_detect_probability = sp.foul_detect_probability;
    t.catchable_area_l_stretch = 1.0;
    t.dist_noise_rate = sp.dist_noise_rate;
    t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
    t.land_dist_noise_rate = sp.land_dist_noise_rate;
    t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
    return t;
}

const PlayerType* fastestType(const std::vector<PlayerType>& types, const ServerParams& sp) {
    const PlayerType* best = nullptr;
    for (const PlayerType& t : types)
        if (!best || t.terminalSpeed(sp.max_dash_power) > best->terminalSpeed(sp.max_dash_power)) best = &t;
    return best;
}

const std::vector<ParamInfo>& serverParamInfo() {
    static const std::vector<ParamInfo> v = infos(serverFields());
    return v;
}

const std::vector<ParamInfo>& playerParamInfo() {
    static const std::vector<ParamInfo> v = infos(playerFields());
    return v;
}

Result<bool> setServerParam(ServerParams& sp, std::string_view name, std::string_view value) {
    const auto* f = lookup(serverFields(), name);
    if (!f) return makeError("unknown server parameter 'server::" + std::string(name) + "'");
    return setField(sp, *f, value);
}

Result<bool> setPlayerParam(PlayerParams& pp, std::string_view name, std::string_view value) {
    const auto* f = lookup(playerFields(), name);
    if (!f) return makeError("unknown player parameter 'player::" + std::string(name) + "'");
    return setField(pp, *f, value);
}

std::string serverParamText(const ServerParams& sp, std::string_view name) {
    std::string out;
    if (const auto* f = lookup(serverFields(), name)) appendValue(out, sp, *f);
    return out;
}

std::string serializeServerParams(const ServerParams& sp, int max_version) {
    std::string out = "(server_param ";
    out.reserve(6000);
    for (const auto& f : serverFields()) {
        if (f.info.version > max_version) continue;
        out += '(';
        out += f.info.name;
        out += ' ';
        appendValue(out, sp, f);
        out += ')';
    }
    out += ')';
    return out;
}

std::string serializePlayerParams(const PlayerParams& pp, int max_version) {
    std::string out = "(player_param ";
    for (const auto& f : playerFields()) {
        if (f.info.version > max_version) continue;
        out += '(';
        out += f.info.name;
        out += ' ';
        appendValue(out, pp, f);
        out += ')';
    }
    out += ')';
    return out;
}

std::string serializePlayerType(const PlayerType& t, int max_version) {
    std::string out = "(player_type (id ";
    out += std::to_string(t.id);
    out += ')';
    for (const auto& f : typeFields()) {
        if (f.version > max_version) continue;
        out += '(';
        out += f.name;
        out += ' ';
        appendNumber(out, t.*(f.ptr));
        out += ')';
    }
    out += ')';
    return out;
}

Result<ServerParams> parseServerParams(const Sexp& message) {
    return parseParamMessage(message, "server_param", serverFields());
}

Result<PlayerParams> parsePlayerParams(const Sexp& message) {
    return parseParamMessage(message, "player_param", playerFields());
}

Result<PlayerType> parsePlayerType(const Sexp& message) {
    if (message.head() != "player_type") return makeError("expected (player_type ...)", message.offset());
    PlayerType t;
    bool have_id = false;
    bool first = true;
    for (Sexp item : message) {
        if (first) {
            first = false;
            continue;
        }
        if (!item.isList() || item.size() != 2 || !item[0].isAtom()) {
            return makeError("malformed entry in player_type", item.offset());
        }
        const std::string_view name = item[0].text();
        if (name == "id") {
            auto id = item[1].toInt();
            if (!id) return id.error();
            t.id = static_cast<int>(*id);
            have_id = true;
            continue;
        }
        for (const auto& f : typeFields()) {
            if (f.name == name) {
                auto v = item[1].toDouble();
                if (!v) return v.error();
                t.*(f.ptr) = *v;
                break;
            }
        }
    }
    if (!have_id) return makeError("player_type without (id N)", message.offset());
    return t;
}

}  // namespace fuzzball::core
