// `gamecam compare ACTUAL.png EXPECTED.png [--diff DIFF.png] ...`: the golden comparator as a
// command (interfaces.md section 2).
#pragma once

namespace gamecam::render {

/// Runs the compare command. argv[0] is the program name shown in --help (e.g. pass
/// `argc - 1, argv + 1` from `gamecam` so that it reads "compare"). Options:
///   ACTUAL EXPECTED              the two PNGs (EXPECTED is the golden)
///   --diff FILE                  write the diff image (see makeDiffImage()) when the sizes match
///   --json FILE                  write the verdict and figures as one flat JSON object
///   --threshold N                CompareTolerance::channelThreshold (default 8)
///   --max-fraction F             CompareTolerance::maxDifferingFraction (default 0.005)
///   --block-size N               CompareTolerance::blockSize (default 16)
///   --max-block-fraction F       CompareTolerance::maxBlockFraction (default 0.25)
///   -q, --quiet                  print nothing on a match
/// Prints the verdict and figures on stdout, errors on stderr. Returns the exit code:
/// 0 the images match (identical or within the tolerance), 1 they differ (the figures are
/// printed), 2 bad input: an unreadable, missing or corrupt PNG, images of different sizes
/// (the wrong golden, not a rendering change), bad options, or an unwritable --diff/--json.
int compareMain(int argc, char** argv);

}  // namespace gamecam::render
