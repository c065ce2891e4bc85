// Tests of the failure artefacts and the HTML report.
#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include <gamecam/render/compare_report.h>
#include <gamecam/render/json_file.h>
#include <gamecam/render/png_io.h>

#include "compare_test_images.h"
#include "synthetic_frame.h"
#include "test_support.h"

namespace gamecam::render {
namespace {

using testing::makeSyntheticFrame;
using testing::ScratchFolder;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes the artefacts of a missing-pillar failure, as a golden test would.
FailureArtefacts failPillarShot(const std::string& folder, const ShotDescription& shot) {
  const Image actual = makeSyntheticFrame(320, 180);
  const Image expected = testing::withPillar(actual, 100, 60, 12, 40);
  return writeFailureArtefacts(folder, shot, actual, expected, compareImages(actual, expected));
}

TEST(FailureArtefacts, WritesTheThreeImagesAndTheFigures) {
  ScratchFolder folder;
  const ShotDescription shot{"courtyard_iso", "tour", "tests/golden/tour/courtyard_iso.png",
                             "update: cmake --build build --target update-goldens"};
  const FailureArtefacts files = failPillarShot(folder / "failures", shot);
  EXPECT_EQ(files.json, folder / "failures/tour--courtyard_iso.json");
  EXPECT_EQ(readPng(files.expectedPng).rgba,
            testing::withPillar(makeSyntheticFrame(320, 180), 100, 60, 12, 40).rgba);
  EXPECT_EQ(readPng(files.actualPng).rgba, makeSyntheticFrame(320, 180).rgba);
  EXPECT_EQ(readPng(files.diffPng).width, 320);

  const Json v = parseJson(readText(files.json), files.json);
  EXPECT_EQ(v["format"], "gamecam-compare-failure/1");
  EXPECT_EQ(v["shot"]["golden"], "tests/golden/tour/courtyard_iso.png");
  EXPECT_EQ(v["verdict"], "different");
  EXPECT_EQ(v["figures"]["differing_pixels"], 480);
  EXPECT_EQ(v["figures"]["worst_block_fraction"], 0.75);
  EXPECT_EQ(v["images"]["diff"], "tour--courtyard_iso.diff.png");
  EXPECT_EQ(v["tolerance"]["block_size"], 16);
}

TEST(FailureArtefacts, KeepsTheFailureFileFormat) {
  // The layout readers rely on: these members, in this order, of these types.
  ScratchFolder folder;
  const FailureArtefacts files = failPillarShot(folder.path(), {"pillar", "", "", "a note"});
  const Json v = parseJson(readText(files.json), files.json);
  std::vector<std::string> keys;
  for (const auto& [key, value] : v.items()) keys.push_back(key);
  EXPECT_EQ(keys,
            (std::vector<std::string>{"format", "shot", "verdict", "reason", "images",
                                      "actual_size", "expected_size", "figures", "tolerance"}));
  EXPECT_EQ(v["shot"],
            Json({{"name", "pillar"}, {"group", ""}, {"golden", ""}, {"note", "a note"}}));
  EXPECT_EQ(v["actual_size"], Json({320, 180}));
  EXPECT_TRUE(v["figures"]["changed_pixels"].is_number_integer());
  EXPECT_TRUE(v["figures"]["differing_fraction"].is_number_float());
  EXPECT_EQ(v["figures"].size(), 11u);
  EXPECT_EQ(v["tolerance"].size(), 4u);
  EXPECT_TRUE(v["tolerance"]["channel_threshold"].is_number_integer());
}

TEST(FailureArtefacts, WritesNoDiffForImagesOfAnotherSize) {
  ScratchFolder folder;
  const Image actual = makeSyntheticFrame(64, 36), expected = makeSyntheticFrame(64, 32);
  const FailureArtefacts files = writeFailureArtefacts(folder.path(), {"small", "", "", ""}, actual,
                                                       expected, compareImages(actual, expected));
  EXPECT_TRUE(files.diffPng.empty());
  EXPECT_EQ(folder.entries(),
            (std::vector<std::string>{"small.actual.png", "small.expected.png", "small.json"}));
  const Json v = parseJson(readText(files.json), files.json);
  EXPECT_EQ(v["verdict"], "size mismatch");
  EXPECT_TRUE(v["images"]["diff"].is_null());
}

TEST(FailureArtefacts, KeepsOddShotNamesInsideTheFolder) {
  EXPECT_EQ(artefactId({"../../etc/passwd", "a b", "", ""}), "a_b--.._.._etc_passwd");
  EXPECT_EQ(artefactId({".hidden", "", "", ""}), "_hidden");
}

TEST(HtmlReport, ShowsEveryFailedShotWithLinksToExistingImages) {
  ScratchFolder folder;
  failPillarShot(folder.path(), {"pillar", "thesis", "tests/golden/thesis/pillar.png", ""});
  failPillarShot(folder.path(), {"<b>bold</b> & \"quoted\"", "tour", "", "note with <script>"});
  const Image a = makeSyntheticFrame(64, 36), b = makeSyntheticFrame(64, 32);
  writeFailureArtefacts(folder.path(), {"resized", "tour", "", ""}, a, b, compareImages(a, b));

  const std::string page = writeHtmlReport(folder.path());
  EXPECT_EQ(page, folder / "report.html");
  const std::string html = readText(page);

  for (const char* name :
       {"pillar", "resized", "&lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot;"}) {
    EXPECT_NE(html.find(name), std::string::npos) << name;
  }
  EXPECT_EQ(html.find("<script>"), std::string::npos);  // escaped, not injected
  EXPECT_NE(html.find("note with &lt;script&gt;"), std::string::npos);
  EXPECT_NE(html.find("3 failed shots"), std::string::npos);
  EXPECT_NE(html.find("no diff image (sizes differ)"), std::string::npos);
  EXPECT_LT(html.find("thesis / </span>pillar"), html.find("tour / </span>resized"));

  // Every image link resolves to a file next to the page, and each shot has its three.
  const std::regex link("(?:src|href)=\"([^\"#]+)\"");
  std::set<std::string> targets;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it) {
    targets.insert((*it)[1]);
  }
  EXPECT_EQ(targets.size(), 3u + 3u + 2u);
  for (const auto& t : targets) {
    EXPECT_TRUE(std::filesystem::exists(folder / t)) << t;
  }
  EXPECT_TRUE(targets.count("thesis--pillar.diff.png"));
}

TEST(HtmlReport, ListsUnreadableFailureFilesAndIgnoresOtherJson) {
  ScratchFolder folder;
  failPillarShot(folder.path(), {"pillar", "", "", ""});
  std::ofstream(folder / "broken.json") << "{\"format\": \"gamecam-compare-failure/1\", ";
  std::ofstream(folder / "summary.json") << "{\"frames\": 1200}";
  const std::string html = readText(writeHtmlReport(folder.path()));
  EXPECT_NE(html.find("1 failed shot "), std::string::npos);
  EXPECT_NE(html.find("could not be read"), std::string::npos);
  EXPECT_NE(html.find("<li><code>" + (folder / "broken.json") + ":1:41: error: "),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("summary.json"), std::string::npos);
  const auto records = readFailureRecords(folder.path());
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].shot.name, "pillar");
  EXPECT_FALSE(records[1].error.empty());
}

TEST(HtmlReport, SaysSoWhenNothingFailed) {
  ScratchFolder folder;
  const std::string html = readText(writeHtmlReport(folder.path()));
  EXPECT_NE(html.find("No failed shots"), std::string::npos);
}

TEST(HtmlReport, MarksAnImageThatWasDeleted) {
  ScratchFolder folder;
  const FailureArtefacts files = failPillarShot(folder.path(), {"pillar", "", "", ""});
  std::filesystem::remove(files.actualPng);
  const std::string html = readText(writeHtmlReport(folder.path()));
  EXPECT_NE(html.find("missing: pillar.actual.png"), std::string::npos);
}

}  // namespace
}  // namespace gamecam::render
