// The rcmsim executable: everything lives in rcmsim::app so that tests can drive it too.
#include "rcmsim/app/cli.hpp"

int main(int argc, char** argv) { return rcmsim::app::runCommandLine(argc, argv); }
