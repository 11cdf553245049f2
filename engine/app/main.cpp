#include <csignal>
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
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported like a full disk,
  // instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  const int status =
      mdsph::run_cli(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
  // The results printed on stdout (timing tables, plans, fits) count as output too.
  if (!(std::cout << std::flush)) {
    std::cerr << "mdsph: I/O error: cannot write standard output\n";
    return status == 0 ? 4 : status;
  }
  return status;
}
