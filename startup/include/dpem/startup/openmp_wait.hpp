// OpenMP threads that wait at the end of a stage spin for a long time by default (GNU libgomp:
// 300000 spins). On a machine busy with other work, that spinning takes the core the other thread
// needs: a 2-thread solve became up to 15x slower than a 1-thread one. A short spin then sleep
// keeps the hand-off fast on an idle machine and cheap on a busy one. libgomp reads its settings
// when it loads, before main, so a program restarts itself once with the setting.
//
// Re-executing the process is the executable's business, never a library's (a library cannot
// know whether its host may be restarted: a Python interpreter, a user's program): so this lives
// in the internal startup library that only dpem's own programs link (the CLI, the benchmarks),
// not in dpem::dp.
#pragma once

namespace dpem::startup {

// Call first thing in main(argv): unless the user set OMP_WAIT_POLICY or GOMP_SPINCOUNT, sets
// GOMP_SPINCOUNT=1000 and re-executes the program with the same arguments. Returns (and the
// program runs as it is) when a setting is present or the restart fails.
void PreferShortOpenMpSpinning(char** argv);

}  // namespace dpem::startup
