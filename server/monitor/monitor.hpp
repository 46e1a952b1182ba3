// Monitor clients on the player port (reference 7.1): `(dispinit version N)` with N = 3..5
// gets the parameter burst and then a text show every cycle (v5 with the focus point and
// 12 counters, v3/v4 the monitor-v4 player body); `(dispstart)` kicks off, `(dispbye)`
// leaves. The binary protocols (dispinit without version, version 2) and JSON (-1) are not
// offered: such a monitor is not registered and gets nothing.
#pragma once

#include <string>

#include "server/world/world.hpp"

namespace fuzzball::server {

// `(show T (pm N) (tm L R LS RS [pens]) ((b) ...) ((l 1) ...) ...)`.
std::string monitorShow(const World& w, int version);

}  // namespace fuzzball::server
