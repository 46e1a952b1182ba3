// ServerParams, PlayerParams and PlayerType: plain value types with the rcssserver 19
// defaults, filled from the server's messages (`(server_param ...)`, `(player_param ...)`,
// `(player_type ...)`) or from `server::NAME=VALUE` / `player::NAME=VALUE` arguments.
// No singletons: every user holds its own copy.
#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "core/player_params_table.hpp"
#include "core/result.hpp"
#include "core/server_params_table.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core {

enum class ParamKind { Bool, Int, Double, String };

namespace param_detail {
using Bool = bool;
using Int = int;
using Double = double;
using String = std::string;
}  // namespace param_detail

struct ServerParams {
#define FUZZBALL_X(kind, name, def, ver) param_detail::kind name = def;
    FUZZBALL_SERVER_PARAMS(FUZZBALL_X)
#undef FUZZBALL_X

    // Derived values, as rcssserver computes them.
    double kickableArea() const { return player_size + kickable_margin + ball_size; }
    double controlRadiusWidth() const { return control_radius - player_size; }
    int halfTimeCycles() const { return half_time * 1000 / simulator_step; }
    int extraHalfTimeCycles() const { return extra_half_time * 1000 / simulator_step; }
};

struct PlayerParams {
#define FUZZBALL_X(kind, name, def, ver) param_detail::kind name = def;
    FUZZBALL_PLAYER_PARAMS(FUZZBALL_X)
#undef FUZZBALL_X
};

// sqrt(105^2 + 68^2): the v19 observation lengths (printed 125.096).
inline const double kPitchDiagonal = std::sqrt(105.0 * 105.0 + 68.0 * 68.0);

// One heterogeneous player type; field order is the v19 `player_type` message order.
struct PlayerType {
    int id = 0;
    double player_speed_max = 1.05;
    double stamina_inc_max = 45.0;
    double player_decay = 0.4;
    double inertia_moment = 5.0;
    double dash_power_rate = 0.006;
    double player_size = 0.3;
    double kickable_margin = 0.7;
    double kick_rand = 0.1;
    double extra_stamina = 50.0;
    double effort_max = 1.0;
    double effort_min = 0.6;
    double kick_power_rate = 0.027;
    double foul_detect_probability = 0.5;
    double catchable_area_l_stretch = 1.0;
    double unum_far_length = 20.0;
    double unum_too_far_length = 40.0;
    double team_far_length = kPitchDiagonal;
    double team_too_far_length = kPitchDiagonal;
    double player_max_observation_length = kPitchDiagonal;
    double ball_vel_far_length = 20.0;
    double ball_vel_too_far_length = 40.0;
    double ball_max_observation_length = kPitchDiagonal;
    double flag_chg_far_length = 20.0;
    double flag_chg_too_far_length = 40.0;
    double flag_max_observation_length = kPitchDiagonal;
    double dist_noise_rate = 0.0125;
    double focus_dist_noise_rate = 0.0125;
    double land_dist_noise_rate = 0.00125;
    double land_focus_dist_noise_rate = 0.00125;

    double kickableArea(const ServerParams& sp) const {
        return player_size + kickable_margin + sp.ball_size;
    }
    // Terminal speed of a dash of `power` every cycle: v = v * decay + accel, accel = power *
    // dash_power_rate * effort_max, so v = accel / (1 - decay), capped at player_speed_max.
    double terminalSpeed(double power) const {
        const double decay_gap = 1.0 - player_decay > 1e-6 ? 1.0 - player_decay : 1e-6;
        const double v = power * dash_power_rate * effort_max / decay_gap;
        return v < player_speed_max ? v : player_speed_max;
    }
};

// Type 0: the server's own parameters (rcssserver's default player type).
PlayerType defaultPlayerType(const ServerParams& sp);

// Of `types`, the one with the highest top speed (terminalSpeed(max_dash_power)); the first
// of equals; null when there are none.
const PlayerType* fastestType(const std::vector<PlayerType>& types, const ServerParams& sp);

// ---- reflection: name -> field, for command lines and messages ------------------------

struct ParamInfo {
    std::string_view name;
    ParamKind kind;
    int version;  // protocol version from which the server sends it (999: logs only)
};

const std::vector<ParamInfo>& serverParamInfo();  // sorted by name
const std::vector<ParamInfo>& playerParamInfo();  // sorted by name

// Sets one parameter from its text form ("1", "true", "0.5", "\"dir\"" or dir).
// Errors name the parameter: unknown name, or a value of the wrong kind.
Result<bool> setServerParam(ServerParams& sp, std::string_view name, std::string_view value);
Result<bool> setPlayerParam(PlayerParams& pp, std::string_view name, std::string_view value);
// Current value of a parameter as the server prints it (bools 0/1, strings quoted).
std::string serverParamText(const ServerParams& sp, std::string_view name);

// `(server_param (audio_cut_dist 50)...)`: parameters with version <= max_version.
std::string serializeServerParams(const ServerParams& sp, int max_version = 19);
std::string serializePlayerParams(const PlayerParams& pp, int max_version = 19);
// A client of protocol max_version gets the fields of its version and older.
std::string serializePlayerType(const PlayerType& t, int max_version = 19);

// Parsers of the server's messages. Unknown parameter names are skipped (newer servers add
// some); malformed entries are errors with the offset.
Result<ServerParams> parseServerParams(const Sexp& message);
Result<PlayerParams> parsePlayerParams(const Sexp& message);
Result<PlayerType> parsePlayerType(const Sexp& message);

}  // namespace fuzzball::core
