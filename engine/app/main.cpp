#include <cstdlib>
#include <iostream>

#include <unistd.h>

#include "engine/app/cli.hpp"

int main(int argc, char** argv) {
  // Threads that wait for work sleep instead of spinning: a spinning thread on a machine that
  // has other work takes a core from it (or from mdsph's own other threads), and a run on two
  // threads became three times slower than on one. libgomp reads OMP_WAIT_POLICY once, when it
  // is loaded, so mdsph sets it and starts itself again; an OMP_WAIT_POLICY that the user set is
  // kept. If the restart fails, the run goes on with the runtime's default.
  if (!std::getenv("OMP_WAIT_POLICY") && setenv("OMP_WAIT_POLICY", "passive", 1) == 0)
    execv("/proc/self/exe", argv);
  return mdsph::run_cli(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
