// Failure artefacts (PNGs + JSON) and the HTML report of a run.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/compare_report.h>
#include <gamecam/render/diff_image.h>
#include <gamecam/render/json_file.h>
#include <gamecam/render/png_io.h>

namespace gamecam::render {
namespace {

namespace fs = std::filesystem;
constexpr const char* kFormat = "gamecam-compare-failure/1";

std::string joinPath(const std::string& folder, const std::string& name) {
  if (folder.empty()) return name;
  return folder + (folder.back() == '/' ? "" : "/") + name;
}

void ensureFolder(const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) {
    throw std::runtime_error("cannot write failure artefacts into '" + folder +
                             "': " + (ec ? ec.message() : std::string("not a folder")));
  }
}

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A relative file name as a URL path: unreserved characters and '/' kept, the rest %XX.
std::string urlPath(const std::string& path) {
  std::string out;
  for (const unsigned char c : path) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
        c == '.' || c == '_' || c == '~' || c == '/') {
      out += char(c);
    } else {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", c);
      out += buffer;
    }
  }
  return out;
}

std::string percentText(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g %%", fraction * 100.0);
  return buffer;
}

std::string figureText(const Json& v) {
  if (v.is_number() || v.is_boolean()) return v.dump();
  if (v.is_string()) return v.get<std::string>();
  return "-";
}

std::string textOf(const Json& v) { return v.is_string() ? v.get<std::string>() : std::string(); }
double numberOf(const Json& v) { return v.is_number() ? v.get<double>() : 0.0; }

// The figures member of a failure file.
Json figuresJson(const CompareResult& r) {
  return {{"changed_pixels", r.changedPixels},
          {"differing_pixels", r.differingPixels},
          {"differing_fraction", r.differingFraction},
          {"max_channel_delta", r.maxChannelDelta},
          {"mean_channel_delta", r.meanChannelDelta},
          {"worst_block_x", r.worstBlockX},
          {"worst_block_y", r.worstBlockY},
          {"worst_block_width", r.worstBlockWidth},
          {"worst_block_height", r.worstBlockHeight},
          {"worst_block_differing_pixels", r.worstBlockDifferingPixels},
          {"worst_block_fraction", r.worstBlockFraction}};
}

const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 1.5em; background: #f4f4f6; color: #1d1d22; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
.meta { color: #555; margin-top: 0; }
table { border-collapse: collapse; margin: 0.6em 0; }
td, th { border: 1px solid #c9c9d2; padding: 0.2em 0.6em; text-align: left; font-size: 0.92em; }
th { background: #e6e6ec; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
section.shot { background: #fff; border: 1px solid #d4d4dc; border-radius: 6px; padding: 0.8em 1em;
  margin: 1.2em 0; }
section.shot h2 { font-size: 1.15em; margin: 0 0 0.3em 0; }
.group { color: #666; font-weight: normal; }
.verdict { display: inline-block; margin-left: 0.6em; padding: 0 0.5em; border-radius: 4px;
  background: #c0263b; color: #fff; font-size: 0.8em; vertical-align: middle; }
.reason { margin: 0.2em 0 0.6em 0; }
.images { display: grid; grid-template-columns: repeat(3, 1fr); gap: 0.6em; }
figure { margin: 0; }
figure img { width: 100%; height: auto; image-rendering: pixelated; border: 1px solid #bbb;
  background: repeating-conic-gradient(#ddd 0 25%, #fff 0 50%) 0 0 / 16px 16px; }
figcaption { font-size: 0.85em; color: #444; text-align: center; }
.missing { border: 1px dashed #c0263b; color: #c0263b; padding: 2em 0.5em; text-align: center; }
.legend { font-size: 0.85em; color: #444; }
.swatch { display: inline-block; width: 0.9em; height: 0.9em; vertical-align: middle;
  border: 1px solid #888; margin: 0 0.2em 0 0.8em; }
code { background: #ececf1; padding: 0 0.25em; border-radius: 3px; }
.error { color: #c0263b; }
)";

}  // namespace

std::string artefactId(const ShotDescription& shot) {
  std::string id = shot.group.empty() ? shot.name : shot.group + "--" + shot.name;
  for (char& c : id) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) c = '_';
  }
  if (!id.empty() && id[0] == '.') id[0] = '_';  // no hidden files
  return id;
}

FailureArtefacts writeFailureArtefacts(const std::string& folder, const ShotDescription& shot,
                                       const Image& actual, const Image& expected,
                                       const CompareResult& result,
                                       const CompareTolerance& tolerance) {
  if (shot.name.empty()) throw std::invalid_argument("writeFailureArtefacts: the shot has no name");
  ensureFolder(folder);
  const std::string id = artefactId(shot);
  FailureArtefacts files;
  files.expectedPng = joinPath(folder, id + ".expected.png");
  files.actualPng = joinPath(folder, id + ".actual.png");
  files.json = joinPath(folder, id + ".json");
  const std::string diffPath = joinPath(folder, id + ".diff.png");

  writePng(files.expectedPng, expected);
  writePng(files.actualPng, actual);
  const bool sameSize = actual.width == expected.width && actual.height == expected.height;
  if (sameSize) {
    writePng(diffPath, makeDiffImage(actual, expected, tolerance));
    files.diffPng = diffPath;
  } else {
    std::error_code ec;
    fs::remove(diffPath, ec);  // a stale diff of an earlier run would be misleading
  }

  const Json j = {{"format", kFormat},
                  {"shot",
                   {{"name", shot.name},
                    {"group", shot.group},
                    {"golden", shot.goldenPath},
                    {"note", shot.note}}},
                  {"verdict", toString(result.verdict)},
                  {"reason", result.reason},
                  {"images",
                   {{"expected", id + ".expected.png"},
                    {"actual", id + ".actual.png"},
                    {"diff", sameSize ? Json(id + ".diff.png") : Json(nullptr)}}},
                  {"actual_size", {result.actualWidth, result.actualHeight}},
                  {"expected_size", {result.expectedWidth, result.expectedHeight}},
                  {"figures", figuresJson(result)},
                  {"tolerance",
                   {{"channel_threshold", tolerance.channelThreshold},
                    {"max_differing_fraction", tolerance.maxDifferingFraction},
                    {"block_size", tolerance.blockSize},
                    {"max_block_fraction", tolerance.maxBlockFraction}}}};
  writeFileAtomically(files.json, jsonText(j));
  return files;
}

namespace {

struct ParsedFailure {
  FailureRecord record;
  Json value;
};

std::vector<ParsedFailure> readFailures(const std::string& folder) {
  std::error_code ec;
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0 && name[0] != '.' &&
        entry.is_regular_file()) {
      paths.push_back(joinPath(folder, name));
    }
  }
  if (ec) {
    throw std::runtime_error("cannot read the failure folder '" + folder + "' (" + ec.message() +
                             ")");
  }
  std::vector<ParsedFailure> failures;
  for (const std::string& path : paths) {
    ParsedFailure f;
    f.record.jsonPath = path;
    try {
      f.value = readJsonFile(path);
    } catch (const std::exception& e) {
      f.record.error = e.what();
      f.record.shot.name = fs::path(path).filename().string();
      failures.push_back(std::move(f));
      continue;
    }
    const Json& v = f.value;
    if (textOf(memberOf(v, "format")) != kFormat) continue;  // some other JSON: not ours
    const Json& shot = memberOf(v, "shot");
    f.record.shot.name = textOf(memberOf(shot, "name"));
    f.record.shot.group = textOf(memberOf(shot, "group"));
    f.record.shot.goldenPath = textOf(memberOf(shot, "golden"));
    f.record.shot.note = textOf(memberOf(shot, "note"));
    f.record.verdict = textOf(memberOf(v, "verdict"));
    f.record.reason = textOf(memberOf(v, "reason"));
    const Json& images = memberOf(v, "images");
    f.record.expectedPng = textOf(memberOf(images, "expected"));
    f.record.actualPng = textOf(memberOf(images, "actual"));
    f.record.diffPng = textOf(memberOf(images, "diff"));
    const Json& figures = memberOf(v, "figures");
    f.record.differingFraction = numberOf(memberOf(figures, "differing_fraction"));
    f.record.worstBlockFraction = numberOf(memberOf(figures, "worst_block_fraction"));
    failures.push_back(std::move(f));
  }
  std::sort(failures.begin(), failures.end(), [](const ParsedFailure& a, const ParsedFailure& b) {
    if (a.record.error.empty() != b.record.error.empty()) return a.record.error.empty();
    if (a.record.shot.group != b.record.shot.group)
      return a.record.shot.group < b.record.shot.group;
    if (a.record.shot.name != b.record.shot.name) return a.record.shot.name < b.record.shot.name;
    return a.record.jsonPath < b.record.jsonPath;
  });
  return failures;
}

std::string imageCell(const std::string& folder, const std::string& file, const char* label) {
  std::string html = "<figure>";
  if (file.empty()) {
    html += "<div class=\"missing\">no " + std::string(label) + " image (sizes differ)</div>";
  } else if (!fs::exists(joinPath(folder, file))) {
    html += "<div class=\"missing\">missing: " + escapeHtml(file) + "</div>";
  } else {
    const std::string href = escapeHtml(urlPath(file));
    html += "<a href=\"" + href + "\"><img src=\"" + href + "\" alt=\"" + label + "\"></a>";
  }
  html += "<figcaption>" + std::string(label) + "</figcaption></figure>";
  return html;
}

}  // namespace

std::vector<FailureRecord> readFailureRecords(const std::string& folder) {
  std::vector<FailureRecord> records;
  for (auto& f : readFailures(folder)) records.push_back(std::move(f.record));
  return records;
}

std::string writeHtmlReport(const std::string& folder, const std::string& title) {
  const std::vector<ParsedFailure> failures = readFailures(folder);
  std::size_t good = 0;
  for (const auto& f : failures) good += f.record.error.empty() ? 1 : 0;

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html +=
      "<title>" + escapeHtml(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>" + escapeHtml(title) + "</h1>\n";
  html += "<p class=\"meta\">" + std::to_string(good) + " failed shot" + (good == 1 ? "" : "s") +
          " in <code>" + escapeHtml(folder) + "</code></p>\n";
  if (failures.empty()) {
    html += "<p>No failed shots: every comparison passed.</p>\n";
  } else {
    html +=
        "<table>\n<tr><th>group</th><th>shot</th><th>verdict</th>"
        "<th>differing</th><th>worst block</th></tr>\n";
    for (const auto& f : failures) {
      const FailureRecord& r = f.record;
      if (!r.error.empty()) continue;
      const std::string anchor = escapeHtml(urlPath(artefactId(r.shot)));
      const bool sized = r.verdict != toString(CompareVerdict::SizeMismatch);
      html += "<tr><td>" + escapeHtml(r.shot.group) + "</td><td><a href=\"#" + anchor + "\">" +
              escapeHtml(r.shot.name) + "</a></td><td>" + escapeHtml(r.verdict) +
              "</td><td class=\"num\">" + (sized ? percentText(r.differingFraction) : "-") +
              "</td><td class=\"num\">" + (sized ? percentText(r.worstBlockFraction) : "-") +
              "</td></tr>\n";
    }
    html += "</table>\n";
    html +=
        "<p class=\"legend\">Diff images: <span class=\"swatch\" style=\"background:#555\">"
        "</span>unchanged (the expected image, dimmed) <span class=\"swatch\" "
        "style=\"background:#404082\"></span>changed within the channel threshold "
        "<span class=\"swatch\" style=\"background:#f0f\"></span>differs, just above it "
        "<span class=\"swatch\" style=\"background:#f00\"></span>differs by up to 255 "
        "<span class=\"swatch\" style=\"background:#ffe600\"></span>outline of the worst "
        "block</p>\n";
  }

  static const char* kFigures[][2] = {
      {"changed_pixels", "changed pixels"},
      {"differing_pixels", "differing pixels"},
      {"differing_fraction", "differing fraction"},
      {"worst_block_differing_pixels", "worst block: differing pixels"},
      {"worst_block_fraction", "worst block: fraction"},
      {"max_channel_delta", "max channel delta"},
      {"mean_channel_delta", "mean channel delta"},
  };
  for (const auto& f : failures) {
    const FailureRecord& r = f.record;
    if (!r.error.empty()) continue;
    const Json& figures = memberOf(f.value, "figures");
    const Json& tol = memberOf(f.value, "tolerance");
    html += "<section class=\"shot\" id=\"" + escapeHtml(urlPath(artefactId(r.shot))) + "\">\n";
    html += "<h2>";
    if (!r.shot.group.empty())
      html += "<span class=\"group\">" + escapeHtml(r.shot.group) + " / </span>";
    html += escapeHtml(r.shot.name) + "<span class=\"verdict\">" + escapeHtml(r.verdict) +
            "</span></h2>\n";
    html += "<p class=\"reason\">" + escapeHtml(r.reason) + "</p>\n";
    html += "<div class=\"images\">" + imageCell(folder, r.expectedPng, "expected") +
            imageCell(folder, r.actualPng, "actual") + imageCell(folder, r.diffPng, "diff") +
            "</div>\n";
    html += "<table>\n";
    const Json& as = memberOf(f.value, "actual_size");
    const Json& es = memberOf(f.value, "expected_size");
    if (as.is_array() && as.size() == 2 && es.is_array() && es.size() == 2) {
      html += "<tr><th>size</th><td>actual " + escapeHtml(figureText(as[0])) + "x" +
              escapeHtml(figureText(as[1])) + ", expected " + escapeHtml(figureText(es[0])) + "x" +
              escapeHtml(figureText(es[1])) + "</td></tr>\n";
    }
    if (r.verdict != toString(CompareVerdict::SizeMismatch)) {
      for (const auto& fig : kFigures) {
        const Json& value = memberOf(figures, fig[0]);
        const std::string key = fig[0];
        std::string text = figureText(value);
        if (value.is_number()) {
          char buffer[48];
          if (key.find("fraction") != std::string::npos) {
            text = percentText(value.get<double>());
          } else if (key == "mean_channel_delta") {
            std::snprintf(buffer, sizeof buffer, "%.3f", value.get<double>());
            text = buffer;
          }
        }
        html += "<tr><th>" + std::string(fig[1]) + "</th><td class=\"num\">" + escapeHtml(text) +
                "</td></tr>\n";
      }
      html += "<tr><th>worst block</th><td>" +
              escapeHtml(figureText(memberOf(figures, "worst_block_width"))) + "x" +
              escapeHtml(figureText(memberOf(figures, "worst_block_height"))) + " at (" +
              escapeHtml(figureText(memberOf(figures, "worst_block_x"))) + ", " +
              escapeHtml(figureText(memberOf(figures, "worst_block_y"))) + ")</td></tr>\n";
    }
    html += "<tr><th>tolerance</th><td>channel delta &gt; " +
            escapeHtml(figureText(memberOf(tol, "channel_threshold"))) + " differs; at most " +
            escapeHtml(percentText(numberOf(memberOf(tol, "max_differing_fraction")))) +
            " of the image and " +
            escapeHtml(percentText(numberOf(memberOf(tol, "max_block_fraction")))) + " of any " +
            escapeHtml(figureText(memberOf(tol, "block_size"))) + "x" +
            escapeHtml(figureText(memberOf(tol, "block_size"))) + " block</td></tr>\n";
    if (!r.shot.goldenPath.empty()) {
      html +=
          "<tr><th>golden</th><td><code>" + escapeHtml(r.shot.goldenPath) + "</code></td></tr>\n";
    }
    html += "</table>\n";
    if (!r.shot.note.empty()) html += "<p class=\"note\">" + escapeHtml(r.shot.note) + "</p>\n";
    html += "</section>\n";
  }

  bool anyError = false;
  for (const auto& f : failures) {
    if (f.record.error.empty()) continue;
    if (!anyError) html += "<h2 class=\"error\">Failure files that could not be read</h2>\n<ul>\n";
    anyError = true;
    html += "<li><code>" + escapeHtml(f.record.error) + "</code></li>\n";  // names the file
  }
  if (anyError) html += "</ul>\n";
  html += "</body>\n</html>\n";

  const std::string page = joinPath(folder, "report.html");
  writeFileAtomically(page, html);
  return page;
}

}  // namespace gamecam::render
