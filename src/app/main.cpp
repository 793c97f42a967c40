// The wearplace command: everything happens in the library (src/app/cli.cpp).
#include <iostream>

#include "app/cli.hpp"

int main(int argc, char** argv) { return wearplace::app::run_cli(argc, argv, std::cout, std::cerr); }
