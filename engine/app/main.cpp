#include <iostream>

#include "engine/app/cli.hpp"

int main(int argc, char** argv) {
  return mdsph::run_cli(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
