// compareMain(): the `gamecam compare` command, parsed with CLI11.
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/compare_cli.h>
#include <gamecam/render/diff_image.h>
#include <gamecam/render/image_compare.h>
#include <gamecam/render/json_file.h>
#include <gamecam/render/png_io.h>

namespace gamecam::render {

int compareMain(int argc, char** argv) {
  CLI::App app{
      "Compares a rendered PNG with a golden PNG: exact pixel match first, otherwise the "
      "golden-image tolerance (a per-pixel channel threshold, a maximum fraction of differing "
      "pixels, and a block-local limit that catches small concentrated changes).\n"
      "Exit codes: 0 match, 1 differ (figures printed), 2 bad input (unreadable or corrupt PNG, "
      "different sizes, bad options).",
      argc > 0 ? argv[0] : "compare"};
  std::string actualPath, expectedPath, diffPath, jsonPath;
  CompareTolerance tolerance;
  bool quiet = false;
  app.add_option("ACTUAL", actualPath, "the rendered PNG")->required();
  app.add_option("EXPECTED", expectedPath, "the golden PNG")->required();
  app.add_option("--diff", diffPath, "write the diff image here (PNG) when the sizes match");
  app.add_option("--json", jsonPath, "write the figures here (JSON)");
  app.add_option("--threshold", tolerance.channelThreshold,
                 "a pixel differs when a channel differs by more than this")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  app.add_option("--max-fraction", tolerance.maxDifferingFraction,
                 "largest fraction of differing pixels in the whole image")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--block-size", tolerance.blockSize, "side of the block-local window, pixels")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  app.add_option("--max-block-fraction", tolerance.maxBlockFraction,
                 "largest fraction of differing pixels in any block")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "print nothing when the images match");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  const std::string prog = argc > 0 ? argv[0] : "compare";
  Image actual, expected;
  try {
    actual = readPng(actualPath);
    expected = readPng(expectedPath);
  } catch (const std::exception& e) {
    std::cerr << prog << ": error: " << e.what() << "\n";
    return 2;
  }

  const CompareResult result = compareImages(actual, expected, tolerance);
  try {
    if (!diffPath.empty() && result.verdict != CompareVerdict::SizeMismatch) {
      writePng(diffPath, makeDiffImage(actual, expected, tolerance));
    }
    if (!jsonPath.empty()) {
      const Json j = {{"actual", actualPath},
                      {"expected", expectedPath},
                      {"verdict", toString(result.verdict)},
                      {"reason", result.reason},
                      {"differing_pixels", result.differingPixels},
                      {"differing_fraction", result.differingFraction},
                      {"worst_block_x", result.worstBlockX},
                      {"worst_block_y", result.worstBlockY},
                      {"worst_block_fraction", result.worstBlockFraction},
                      {"max_channel_delta", result.maxChannelDelta},
                      {"mean_channel_delta", result.meanChannelDelta}};
      writeFileAtomically(jsonPath, jsonText(j));
    }
  } catch (const std::exception& e) {
    std::cerr << prog << ": error: " << e.what() << "\n";
    return 2;
  }

  if (result.verdict == CompareVerdict::SizeMismatch) {
    std::cerr << prog << ": error: " << actualPath << " vs " << expectedPath << ": "
              << result.reason << "; render at the golden's size or pick the right golden\n";
    return 2;
  }
  if (result.passed()) {
    if (!quiet) {
      std::cout << "match (" << toString(result.verdict) << "): " << actualPath << " vs "
                << expectedPath << "\n";
      if (result.verdict == CompareVerdict::WithinTolerance) {
        std::cout << describeFigures(result, tolerance);
      }
    }
    return 0;
  }
  std::cout << "DIFFERENT: " << actualPath << " vs " << expectedPath << "\n"
            << describeFigures(result, tolerance);
  if (!diffPath.empty()) std::cout << "  diff image:           " << diffPath << "\n";
  return 1;
}

}  // namespace gamecam::render
