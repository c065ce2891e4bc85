// gamecam-compare: the standalone form of `gamecam compare` (same code, compareMain()).
#include <gamecam/render/compare_cli.h>

int main(int argc, char** argv) { return gamecam::render::compareMain(argc, argv); }
