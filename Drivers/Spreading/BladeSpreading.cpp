#include "Drivers/Spreading/BladeSpreading.h"

int main(int argc, char** argv) { return dpm::runDriver<dpm::BladeSpreading>(argc, argv); }
