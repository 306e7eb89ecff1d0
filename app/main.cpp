#include "app/Cli.h"

int main(int argc, char** argv) { return eurosim::app::run_cli(argc, argv); }
