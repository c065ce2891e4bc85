// Failure artefacts of golden-image comparisons (expected, actual and diff PNGs plus a JSON
// file of the figures per failed shot) and the one HTML page that shows a whole run's failures.
#pragma once

#include <string>
#include <vector>

#include <gamecam/render/image_compare.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// What a failed shot is, for the artefacts and the report.
struct ShotDescription {
  std::string name;        ///< the shot, e.g. "courtyard_iso" (required)
  std::string group;       ///< e.g. the script, "tour"; shots are grouped by it (may be empty)
  std::string goldenPath;  ///< where the golden lives, e.g. "tests/golden/tour/courtyard_iso.png"
  std::string note;        ///< free text shown under the shot, e.g. the command that updates it
};

/// The files writeFailureArtefacts() wrote.
struct FailureArtefacts {
  std::string expectedPng;  ///< <folder>/<id>.expected.png
  std::string actualPng;    ///< <folder>/<id>.actual.png
  std::string diffPng;      ///< <folder>/<id>.diff.png; empty when the sizes differ
  std::string json;         ///< <folder>/<id>.json, the figures (see writeFailureArtefacts())
};

/// The file-name stem of a shot: "<group>--<name>" (or "<name>"), every character outside
/// [A-Za-z0-9._-] replaced by '_'.
std::string artefactId(const ShotDescription& shot);

/// Writes the artefacts of one failed comparison into `folder` (created when missing), each
/// file atomically. The JSON file ("format": "gamecam-compare-failure/1") holds the shot
/// description, verdict, reason, sizes, every CompareResult figure, the tolerance and the
/// image file names relative to the JSON file. Existing artefacts of the same shot are
/// replaced. Throws std::runtime_error naming the file that could not be written.
FailureArtefacts writeFailureArtefacts(const std::string& folder, const ShotDescription& shot,
                                       const Image& actual, const Image& expected,
                                       const CompareResult& result,
                                       const CompareTolerance& tolerance = {});

/// Builds `<folder>/report.html` from every `*.json` failure file in `folder` (not its
/// subfolders): a summary table, then per failed shot, grouped and sorted by group and name,
/// the three images side by side (expected | actual | diff, each a link to the full-size
/// file) with the figures, reason, golden path and note. Self-contained (inline CSS, no
/// scripts) except the relative image links; everything written is HTML-escaped. JSON files
/// that cannot be read are listed with the parse error; missing images are marked missing.
/// With no failure files the page says so. Safe to call again after more failures were
/// written (the page is replaced atomically). Returns the page's path; throws
/// std::runtime_error when the folder cannot be read or the page written.
std::string writeHtmlReport(const std::string& folder,
                            const std::string& title = "gamecam golden-image failures");

/// Summary of a failure file, as read back by writeHtmlReport() (exposed for tests and tools).
struct FailureRecord {
  std::string jsonPath;  ///< the file it came from
  std::string error;     ///< non-empty when the file could not be read; other fields empty
  ShotDescription shot;
  std::string verdict;  ///< toString(CompareVerdict)
  std::string reason;
  std::string expectedPng, actualPng, diffPng;  ///< relative to the JSON file's folder
  double differingFraction = 0.0, worstBlockFraction = 0.0;
};

/// Reads every `*.json` failure file of `folder`, sorted by group, then name.
std::vector<FailureRecord> readFailureRecords(const std::string& folder);

}  // namespace gamecam::render
