// The command line of fuzzball-coach, in the style of 2D teams:
//   -h/--host HOST  -p/--port OLCOACH_PORT  -t/--team NAME  --config FILE  --debug
//   --ready-file FILE   (--help for help)
// It loads config/team.yaml (validated, the coach section included), connects to the
// online-coach port with (init TEAM (version 19)), turns its eye on and runs until time
// over, a signal or server silence. Exit codes as the players': 0 game over or signal,
// 1 no server / refused, 2 the server went silent, 3 a bad configuration.
#pragma once

namespace fuzzball::coach {

int runCoachApp(int argc, char** argv);

}  // namespace fuzzball::coach
