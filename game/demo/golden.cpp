// Golden checks and updates.
#include "golden.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/script.h>
#include <gamecam/game/script_error.h>
#include <gamecam/render/atomic_file.h>
#include <gamecam/render/compare_report.h>
#include <gamecam/render/image_compare.h>
#include <gamecam/render/json_file.h>
#include <gamecam/render/png_io.h>

#include "cli_parse.h"
#include "play_options.h"
#include "telemetry.h"

namespace gamecam::game {

namespace fs = std::filesystem;

namespace {

struct GoldenMeta {
  std::string script, backend, glRenderer, glVersion, stateHash;
  std::string avoidance;  ///< the --avoidance the set was played under; empty: the script's
  int width = 0, height = 0;
  std::vector<std::string> shots;
};

render::Json metaJson(const GoldenMeta& m) {
  render::Json j = {{"format", "gamecam-golden/1"}, {"script", m.script}};
  if (!m.avoidance.empty()) j["avoidance"] = m.avoidance;
  j["backend"] = m.backend;
  j["gl_renderer"] = m.glRenderer;
  j["gl_version"] = m.glVersion;
  j["resolution"] = {m.width, m.height};
  j["state_hash"] = m.stateHash;
  j["shots"] = m.shots;
  return j;
}

// The string member `key` of golden.json ("" when absent); throws naming it when it is not one.
std::string metaText(const render::Json& j, const char* key) {
  const render::Json& v = render::memberOf(j, key);
  if (v.is_null()) return "";
  if (!v.is_string()) throw std::runtime_error(std::string("\"") + key + "\" is not a string");
  return v.get<std::string>();
}

// Reads golden.json; on a bad file `error` names it (FILE:LINE:COLUMN when it is no JSON).
bool readMeta(const fs::path& path, GoldenMeta& m, std::string& error) {
  try {
    const render::Json j = render::readJsonFile(path.string());
    if (!j.is_object()) throw std::runtime_error("not a JSON object");
    m.script = metaText(j, "script");
    m.avoidance = metaText(j, "avoidance");
    m.backend = metaText(j, "backend");
    m.glRenderer = metaText(j, "gl_renderer");
    m.glVersion = metaText(j, "gl_version");
    m.stateHash = metaText(j, "state_hash");
    const render::Json& res = render::memberOf(j, "resolution");
    if (!res.is_null()) {
      if (!res.is_array() || res.size() != 2 || !res[0].is_number_integer() ||
          !res[1].is_number_integer()) {
        throw std::runtime_error("\"resolution\" is not [width, height]");
      }
      m.width = res[0].get<int>();
      m.height = res[1].get<int>();
    }
    for (const render::Json& s : render::memberOf(j, "shots")) {
      if (!s.is_string()) throw std::runtime_error("\"shots\" holds a non-string");
      m.shots.push_back(s.get<std::string>());
    }
    return true;
  } catch (const render::JsonError& e) {
    error = e.what();
    return false;
  } catch (const std::exception& e) {
    error = path.string() + ": error: " + e.what();
    return false;
  }
}

std::vector<std::string> screenshotNames(const Script& script) {
  std::vector<std::string> names;
  for (const TimelineEvent& e : script.timeline) {
    if (e.screenshot) names.push_back(*e.screenshot);
  }
  return names;
}

std::string hashHex(std::uint64_t h) {
  char b[24];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// Plays the script into a fresh temporary folder, rendering only the screenshots.
PlayResult playForGolden(const std::string& script, const GoldenOptions& opt,
                         const fs::path& outDir) {
  fs::remove_all(outDir);
  PlayOptions o;
  o.script = script;
  o.outDir = outDir.string();
  o.backend = opt.backend;
  if (!opt.avoidance.empty()) o.avoidance = opt.avoidance;
  o.quiet = true;
  return play(o);
}

fs::path tempOut(const std::string& name) {
  std::string slug = name;
  for (char& c : slug) {
    if (c == '/' || c == '@' || c == '+') c = '_';
  }
  return fs::temp_directory_path() / ("gamecam-golden-" + slug + "-" + std::to_string(::getpid()));
}

std::string updateCommand(const std::string& script, const GoldenOptions& opt) {
  const std::string strategy = opt.avoidance.empty() ? "" : " --avoidance " + opt.avoidance;
  return "gamecam golden update " + script + strategy +
         "   (or: cmake --build build --target update-goldens)";
}

// One script's check. Returns 0, 1 or 2.
int checkOne(const std::string& scriptPath, const GoldenOptions& opt) {
  const std::string name = goldenName(scriptPath, opt.avoidance);
  const Script script = LoadScript(scriptPath);
  const fs::path dir = fs::path(opt.goldenRoot) / name;
  const fs::path out = tempOut(name);
  const PlayResult r = playForGolden(scriptPath, opt, out);
  const std::string hash = hashHex(r.summary.stateHash);

  GoldenMeta meta;
  std::string error;
  fs::path goldenDir = dir;
  if (!fs::exists(dir / "golden.json")) {
    std::printf("FAIL %s: no goldens in %s\n  create them with: %s\n", name.c_str(),
                dir.string().c_str(), updateCommand(scriptPath, opt).c_str());
    fs::remove_all(out);
    return 1;
  }
  const auto badMeta = [&](const std::string& why) {
    std::fprintf(stderr, "%s\n  fix the file, or rewrite it with: %s\n", why.c_str(),
                 updateCommand(scriptPath, opt).c_str());
    fs::remove_all(out);
    return 2;
  };
  if (!readMeta(dir / "golden.json", meta, error)) return badMeta(error);
  bool alternateUsed = false;
  if (meta.glRenderer != r.glRenderer) {
    const fs::path alt = dir / "alt" / rendererSlug(r.glRenderer);
    GoldenMeta altMeta;
    const bool altExists = fs::exists(alt / "golden.json");
    if (altExists && !readMeta(alt / "golden.json", altMeta, error)) return badMeta(error);
    if (altExists) {
      meta = altMeta;
      goldenDir = alt;
      alternateUsed = true;
    } else {
      std::printf(
          "FAIL %s: the goldens were made with '%s', this run renders with '%s' and "
          "has no alternates in %s\n  create them with: gamecam golden update %s%s "
          "--alternate\n",
          name.c_str(), meta.glRenderer.c_str(), r.glRenderer.c_str(), alt.string().c_str(),
          scriptPath.c_str(),
          opt.avoidance.empty() ? "" : (" --avoidance " + opt.avoidance).c_str());
      fs::remove_all(out);
      return 1;
    }
  }

  int failures = 0;
  if (meta.stateHash != hash) {
    ++failures;
    std::printf(
        "FAIL %s: simulation state hash %s, golden %s (camera or player behaviour "
        "changed; telemetry of this run: %s)\n",
        name.c_str(), hash.c_str(), meta.stateHash.c_str(),
        (fs::path(opt.reportDir) / (name + ".telemetry.csv")).string().c_str());
    fs::create_directories((fs::path(opt.reportDir) / name).parent_path());
    fs::copy_file(r.telemetryPath, fs::path(opt.reportDir) / (name + ".telemetry.csv"),
                  fs::copy_options::overwrite_existing);
  }
  const render::CompareTolerance tolerance;
  for (const std::string& shot : screenshotNames(script)) {
    const fs::path golden = goldenDir / (shot + ".png");
    const fs::path actualPath = out / (shot + ".png");
    if (!fs::exists(golden)) {
      ++failures;
      std::printf("FAIL %s/%s: no golden %s\n  create it with: %s\n", name.c_str(), shot.c_str(),
                  golden.string().c_str(), updateCommand(scriptPath, opt).c_str());
      continue;
    }
    const render::Image actual = render::readPng(actualPath.string());
    const render::Image expected = render::readPng(golden.string());
    const render::CompareResult c = render::compareImages(actual, expected, tolerance);
    if (c.passed()) {
      if (!opt.quiet) {
        std::printf("ok   %s/%s (%s)\n", name.c_str(), shot.c_str(), toString(c.verdict));
      }
      continue;
    }
    ++failures;
    render::ShotDescription d;
    d.name = shot;
    d.group = name;
    d.goldenPath = golden.string();
    d.note = "update with: " + updateCommand(scriptPath, opt);
    render::writeFailureArtefacts(opt.reportDir, d, actual, expected, c, tolerance);
    std::printf("FAIL %s/%s: %s\n%s", name.c_str(), shot.c_str(), c.reason.c_str(),
                render::describeFigures(c, tolerance).c_str());
  }
  fs::remove_all(out);
  if (failures > 0) {
    const std::string page = render::writeHtmlReport(opt.reportDir);
    std::printf("%s: %d failure(s); report: %s\n", name.c_str(), failures, page.c_str());
    return 1;
  }
  if (!opt.quiet) {
    std::printf("ok   %s: state hash %s, %zu shot(s)%s\n", name.c_str(), hash.c_str(),
                screenshotNames(script).size(), alternateUsed ? " (alternate goldens)" : "");
  }
  return 0;
}

int updateOne(const std::string& scriptPath, const GoldenOptions& opt) {
  const std::string name = goldenName(scriptPath, opt.avoidance);
  const Script script = LoadScript(scriptPath);
  const fs::path out = tempOut(name);
  const PlayResult r = playForGolden(scriptPath, opt, out);
  fs::path dir = fs::path(opt.goldenRoot) / name;
  if (opt.alternate) dir = dir / "alt" / rendererSlug(r.glRenderer);
  fs::create_directories(dir);
  GoldenMeta meta;
  // the script as the source tree names it (goldenRoot is <source>/tests/golden)
  const fs::path source =
      fs::absolute(opt.goldenRoot).lexically_normal().parent_path().parent_path();
  const fs::path rel = fs::absolute(scriptPath).lexically_normal().lexically_relative(source);
  meta.script = (rel.empty() || *rel.begin() == "..") ? scriptPath : rel.generic_string();
  meta.avoidance = opt.avoidance;
  meta.backend = r.backendName;
  meta.glRenderer = r.glRenderer;
  meta.glVersion = r.glVersion;
  meta.width = script.resolution.x();
  meta.height = script.resolution.y();
  meta.stateHash = hashHex(r.summary.stateHash);
  meta.shots = screenshotNames(script);
  const std::set<std::string> keep(meta.shots.begin(), meta.shots.end());
  for (const auto& entry : fs::directory_iterator(dir)) {  // drop goldens of removed shots
    if (entry.path().extension() == ".png" && !keep.count(entry.path().stem().string())) {
      fs::remove(entry.path());
    }
  }
  for (const std::string& shot : meta.shots) {
    const render::Image img = render::readPng((out / (shot + ".png")).string());
    render::writePng((dir / (shot + ".png")).string(), img);
  }
  render::writeFileAtomically((dir / "golden.json").string(), render::jsonText(metaJson(meta)));
  fs::remove_all(out);
  std::printf("updated %s: %zu shot(s), state hash %s, %s\n", dir.string().c_str(),
              meta.shots.size(), meta.stateHash.c_str(), r.glRenderer.c_str());
  return 0;
}

template <typename F>
int forEachScript(const GoldenOptions& opt, F f) {
  int worst = 0;
  for (const std::string& s : opt.scripts) {
    int rc = 0;
    try {
      rc = f(s, opt);
    } catch (const ScriptError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      rc = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gamecam golden: %s: %s\n", s.c_str(), e.what());
      rc = 2;
    }
    worst = std::max(worst, rc);
  }
  return worst;
}

}  // namespace

std::string goldenName(const std::string& scriptPath) {
  const fs::path p = fs::absolute(scriptPath).lexically_normal();
  std::vector<std::string> parts;
  for (const auto& part : p) parts.push_back(part.string());
  for (size_t i = parts.size(); i-- > 0;) {
    if (parts[i] == "scripts" && i + 1 < parts.size()) {
      fs::path rel;
      for (size_t k = i + 1; k < parts.size(); ++k) rel /= parts[k];
      return rel.replace_extension().generic_string();
    }
  }
  return p.stem().string();
}

std::string goldenName(const std::string& scriptPath, const std::string& avoidance) {
  return avoidance.empty() ? goldenName(scriptPath) : goldenName(scriptPath) + "@" + avoidance;
}

std::string rendererSlug(const std::string& glRenderer) {
  std::string s;
  for (char c : glRenderer) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-';
    if (keep) {
      s += c;
    } else if (!s.empty() && s.back() != '_') {
      s += '_';
    }
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s.empty() ? "unknown" : s;
}

int goldenCheck(const GoldenOptions& options) { return forEachScript(options, checkOne); }
int goldenUpdate(const GoldenOptions& options) { return forEachScript(options, updateOne); }

int goldenMain(int argc, char** argv, const std::string& defaultGoldenRoot) {
  CLI::App app{"Golden-image checks of playthrough scripts (see README 'Golden tests')",
               "gamecam golden"};
  app.require_subcommand(1);
  GoldenOptions o;
  o.goldenRoot = defaultGoldenRoot;
  o.reportDir = "out/golden-report";
  for (const char* verb : {"check", "update"}) {
    CLI::App* sub = app.add_subcommand(
        verb, std::string(verb) == "check"
                  ? "Compare each script's screenshots and state hash with its goldens "
                    "(exit 0 match, 1 differ, 2 bad input)"
                  : "Re-render each script and rewrite its goldens (the only way goldens change)");
    sub->add_option("scripts", o.scripts, "Playthrough scripts")->required();
    sub->add_option("--goldens", o.goldenRoot, "Golden folder (default: the source tree's)");
    sub->add_option("--backend", o.backend, "GL backend: auto, egl, osmesa");
    sub->add_option("--avoidance", o.avoidance,
                    "Play under this avoidance strategy (" + AvoidanceNameList() +
                        "); its goldens are the set <name>@<strategy>")
        ->check(CLI::IsMember(
            std::vector<std::string>(std::begin(kAvoidanceNames), std::end(kAvoidanceNames))));
    sub->add_flag("-q,--quiet", o.quiet, "Print failures only");
    if (std::string(verb) == "check") {
      sub->add_option("--report", o.reportDir,
                      "Folder for failure artefacts and report.html (default out/golden-report)");
    } else {
      sub->add_flag("--alternate", o.alternate,
                    "Write goldens for this renderer under <name>/alt/<renderer>/");
    }
  }
  CLI::App* report = app.add_subcommand(
      "report", "Rebuild report.html from the failure files in the report folder (run last)");
  report->add_option("--report", o.reportDir, "The report folder (default out/golden-report)");
  GAMECAM_PARSE_OR_RETURN(app, argc, argv);
  if (report->parsed()) {
    if (!fs::exists(o.reportDir)) return 0;  // nothing failed
    const std::vector<render::FailureRecord> failures = render::readFailureRecords(o.reportDir);
    if (failures.empty()) return 0;
    std::printf("%zu failed shot(s): %s\n", failures.size(),
                render::writeHtmlReport(o.reportDir).c_str());
    return 0;
  }
  return app.got_subcommand("check") ? goldenCheck(o) : goldenUpdate(o);
}

}  // namespace gamecam::game
