#include "Drivers/Spreading/MultiLayerSpreading.h"

int main(int argc, char** argv) { return dpm::runDriver<dpm::MultiLayerSpreading>(argc, argv); }
