#include "Drivers/Spreading/RollerSpreading.h"

int main(int argc, char** argv) { return dpm::runDriver<dpm::RollerSpreading>(argc, argv); }
