// fuzzball-coach: the Fuzzball online coach (assigns heterogeneous player types by role).
#include "coach/coach_app.hpp"

int main(int argc, char** argv) { return fuzzball::coach::runCoachApp(argc, argv); }
