// gamecam random: generate levels and scripts, play them under each strategy, aggregate.
#include "random_run.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <mutex>
#include <set>
#include <thread>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/script.h>
#include <gamecam/levelgen/random_level.h>
#include <gamecam/levelgen/seeded_random.h>
#include <gamecam/render/atomic_file.h>
#include <gamecam/render/json_file.h>

#include "play_options.h"
#include "random_play.h"
#include "summary_fields.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kSpawnStream = 0x737061776e;  // "spawn": which spawn point
constexpr std::uint64_t kTourStream = 0x746f7572;     // "tour": the tour's script seed
constexpr std::uint64_t kDefaultFirstSeed = 1, kDefaultLastSeed = 20;
constexpr int kMaxJobs = 64;

/// A script ready to play: what it is and where it lies.
struct Prepared {
  std::string level;
  std::optional<std::uint64_t> seed;
  std::string spawn;
  std::string script;
  std::string runsDir;  // runs/<seed or tour>
};

void Need(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

RandomRunOptions Checked(RandomRunOptions o) {
  if (o.levelSeeds.empty()) {
    for (std::uint64_t s = kDefaultFirstSeed; s <= kDefaultLastSeed; ++s) o.levelSeeds.push_back(s);
  }
  if (o.strategies.empty()) {
    for (std::string_view name : kAvoidanceNames) o.strategies.emplace_back(name);
  }
  char minutes[32];
  std::snprintf(minutes, sizeof(minutes), "%g", o.minutes);
  Need(std::isfinite(o.minutes) && o.minutes > 0 && o.minutes <= 60,
       "--minutes " + std::string(minutes) + ": give a length in (0, 60], e.g. --minutes 2");
  Need(o.jobs >= 1 && o.jobs <= kMaxJobs,
       "--jobs " + std::to_string(o.jobs) + ": give 1 to " + std::to_string(kMaxJobs));
  std::set<std::uint64_t> seeds(o.levelSeeds.begin(), o.levelSeeds.end());
  Need(seeds.size() == o.levelSeeds.size(),
       "--level-seeds: a seed is listed twice; list each once");
  for (const std::string& s : o.strategies) {
    Need(IsAvoidanceName(s),
         "--avoidance " + s + ": unknown strategy; use " + AvoidanceNameList(","));
    Need(std::count(o.strategies.begin(), o.strategies.end(), s) == 1,
         "--avoidance: " + s + " is listed twice; list each strategy once");
  }
  Need(!o.outDir.empty(), "--out: give a folder");
  Need(o.screenshots >= 0 && o.screenshots <= 100,
       "--screenshots " + std::to_string(o.screenshots) + ": give 0 to 100");
  return o;
}

void CreateFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create the folder '" + dir.string() + "': " + ec.message() +
                             " (check --out)");
  }
}

std::string SpawnText(std::size_t index, const SpawnPoint& s) {
  return "spawn_" + std::to_string(index + 1) + ": " + s.feature + ", " + s.note;
}

RandomPlayOptions PlayDefaults(const RandomRunOptions& o, std::uint64_t seed) {
  RandomPlayOptions p;
  p.seed = seed;
  p.duration = o.minutes * 60.0;
  p.xPresses = o.xPresses;
  p.screenshots = o.screenshots;
  p.mode = CameraMode::ThirdPerson;
  return p;
}

Prepared PrepareLevel(const RandomRunOptions& o, std::uint64_t levelSeed) {
  const RandomLevel level = BuildRandomLevel(levelSeed);
  const fs::path root(o.outDir);
  const std::string name = level.builder.name();
  render::writeFileAtomically((root / "levels" / (name + ".obj")).string(), level.builder.obj());
  render::writeFileAtomically((root / "levels" / (name + ".mtl")).string(), level.builder.mtl());

  RandomPlayOptions p = PlayDefaults(o, MixSeeds(o.playSeed, levelSeed));
  SeededRandom pick(MixSeeds(p.seed, kSpawnStream));
  const std::size_t spawn = static_cast<std::size_t>(pick.below(level.spawns.size()));
  const SpawnPoint& s = level.spawns[spawn];
  p.level = "../levels/" + name + ".obj";
  p.spawnFeet = s.feet;
  p.spawnYawDeg = s.yawDeg;
  Prepared r{name, levelSeed, SpawnText(spawn, s), "", ""};
  p.comment = "Level " + name + " (levelgen --random " + std::to_string(levelSeed) +
              "), play seed " + std::to_string(o.playSeed) + ", " + r.spawn + ".";
  r.script = (root / "scripts" / (std::to_string(levelSeed) + ".yaml")).string();
  r.runsDir = (root / "runs" / std::to_string(levelSeed)).string();
  render::writeFileAtomically(r.script, RandomPlayScript(p));
  return r;
}

Prepared PrepareTour(const RandomRunOptions& o) {
  const Script tour = LoadScript(o.tourScript);
  RandomPlayOptions p = PlayDefaults(o, MixSeeds(o.playSeed, kTourStream));
  p.level = fs::absolute(tour.level).lexically_normal().string();
  p.levelUpAxis = tour.levelUpAxis;
  p.levelScale = tour.levelScale;
  p.spawnFeet = tour.player.position.cast<double>();
  p.spawnYawDeg = tour.player.yawDeg;
  const fs::path root(o.outDir);
  Prepared r{"tour", std::nullopt, "the spawn of " + o.tourScript, "", ""};
  p.comment = "The tour's level from the spawn of " + o.tourScript + ", play seed " +
              std::to_string(o.playSeed) + ".";
  r.script = (root / "scripts" / "tour.yaml").string();
  r.runsDir = (root / "runs" / "tour").string();
  render::writeFileAtomically(r.script, RandomPlayScript(p));
  return r;
}

std::string RunLine(const RandomRunRecord& r) {
  const Summary& s = r.summary;
  char b[256];
  std::snprintf(b, sizeof(b),
                "%-10s %-10s %6d frames  occluded %5.1f %% (longest %.2f s)  penetrating %5.1f %% "
                "(max %.3f m)  %.2f s\n",
                r.level.c_str(), r.strategy.c_str(), s.frames, 100 * s.occludedFraction,
                s.longestOccluded, 100 * s.penetratingFraction, s.maxPenetration, s.wallTime);
  return b;
}

/// Plays the record's script headless under its strategy and keeps the summary; returns the
/// error message when the play throws.
std::optional<std::string> PlayOne(RandomRunRecord& r) {
  PlayOptions play;
  play.script = r.script;
  play.outDir = r.outDir;
  play.render = false;
  play.avoidance = r.strategy;
  play.quiet = true;
  try {
    r.summary = gamecam::game::play(play).summary;
  } catch (const std::exception& e) {
    return std::string(e.what());
  } catch (...) {
    return std::string("an unknown exception");
  }
  return std::nullopt;
}

/// Plays every record on `jobs` threads (each takes the next record not yet taken). Throws
/// RandomRunError for the first record, in order, that failed.
void PlayAll(std::vector<RandomRunRecord>& records, int jobs, bool quiet) {
  std::vector<std::optional<std::string>> errors(records.size());
  std::atomic<std::size_t> next{0};
  std::mutex printing;
  auto worker = [&] {
    for (std::size_t i = next++; i < records.size(); i = next++) {
      errors[i] = PlayOne(records[i]);
      if (!quiet && !errors[i]) {
        const std::lock_guard<std::mutex> lock(printing);
        std::fputs(RunLine(records[i]).c_str(), stdout);
        std::fflush(stdout);
      }
    }
  };
  std::vector<std::thread> threads;
  const int count = std::min<int>(jobs, static_cast<int>(records.size()));
  for (int t = 1; t < count; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!errors[i]) continue;
    const RandomRunRecord& r = records[i];
    const std::string which =
        r.levelSeed ? "level seed " + std::to_string(*r.levelSeed) : std::string("the tour");
    throw RandomRunError("gamecam random: " + which + " (" + r.strategy + "), script " + r.script +
                         ": " + *errors[i]);
  }
}

std::string Hex(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(v));
  return b;
}

render::Json RecordJson(const RandomRunRecord& r) {
  render::Json j = {{"level", r.level},
                    {"seed", r.levelSeed ? render::Json(*r.levelSeed) : render::Json(nullptr)},
                    {"strategy", r.strategy},
                    {"spawn", r.spawn},
                    {"script", r.script},
                    {"out", r.outDir}};
  for (const SummaryField& f : SummaryFields()) {
    j[f.key] = render::fixedDecimals(f.get(r.summary), f.decimals);
  }
  j["state_hash"] = Hex(r.summary.stateHash);
  return j;
}

std::vector<const Summary*> SummariesOf(const RandomRunResult& result,
                                        const std::string& strategy) {
  std::vector<const Summary*> runs;
  for (const RandomRunRecord& r : result.runs) {
    if (r.strategy == strategy) runs.push_back(&r.summary);
  }
  return runs;
}

render::Json AggregateJson(const RandomRunResult& result, const std::string& strategy) {
  const std::vector<const Summary*> runs = SummariesOf(result, strategy);
  render::Json j = {{"runs", runs.size()}};
  for (const SummaryField& f : SummaryFields()) {
    const FieldAggregate a = Aggregate(f, runs);
    const std::string key = f.key;
    if (f.aggregate & kSumOverRuns) j[key + "_sum"] = render::fixedDecimals(a.sum, f.decimals);
    if (f.aggregate & kMeanOverRuns) j[key + "_mean"] = render::fixedDecimals(a.mean, f.decimals);
    if (f.aggregate & kMaxOverRuns) j[key + "_max"] = render::fixedDecimals(a.max, f.decimals);
  }
  return j;
}

render::Json RandomSummaryJson(const RandomRunOptions& o, const RandomRunResult& result) {
  render::Json runs = render::Json::array();
  for (const RandomRunRecord& r : result.runs) runs.push_back(RecordJson(r));
  render::Json aggregates = render::Json::object();
  for (const std::string& s : result.strategies) aggregates[s] = AggregateJson(result, s);
  return {{"level_seeds", o.levelSeeds}, {"tour", !o.tourScript.empty()},
          {"play_seed", o.playSeed},     {"minutes", render::fixedDecimals(o.minutes, 4)},
          {"x_presses", o.xPresses},     {"strategies", result.strategies},
          {"runs", std::move(runs)},     {"aggregates", std::move(aggregates)}};
}

bool ParseWhole(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.size() > 20) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno == ERANGE || *end != '\0') return false;
  value = v;
  return true;
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

}  // namespace

RandomRunResult runRandom(const RandomRunOptions& given) {
  const RandomRunOptions o = Checked(given);
  const fs::path root(o.outDir);
  for (const char* sub : {"levels", "scripts", "runs"}) CreateFolder(root / sub);
  std::vector<Prepared> scripts;
  for (std::uint64_t seed : o.levelSeeds) scripts.push_back(PrepareLevel(o, seed));
  if (!o.tourScript.empty()) scripts.push_back(PrepareTour(o));

  RandomRunResult result;
  result.strategies = o.strategies;
  for (const Prepared& p : scripts) {
    for (const std::string& strategy : o.strategies) {
      RandomRunRecord r;
      r.level = p.level;
      r.levelSeed = p.seed;
      r.strategy = strategy;
      r.spawn = p.spawn;
      r.script = p.script;
      r.outDir = (fs::path(p.runsDir) / strategy).string();
      CreateFolder(r.outDir);
      result.runs.push_back(std::move(r));
    }
  }
  PlayAll(result.runs, o.jobs, o.quiet);
  result.summaryPath = (root / "random_summary.json").string();
  render::writeFileAtomically(result.summaryPath, render::jsonText(RandomSummaryJson(o, result)));
  return result;
}

std::vector<std::uint64_t> parseSeedList(const std::string& text) {
  const std::string example = "; give seeds like 1-20, 3,7,9 or 1-5,9";
  std::vector<std::uint64_t> seeds;
  for (const std::string& part : SplitCommas(text)) {
    const std::size_t dash = part.find('-');
    std::uint64_t a = 0, b = 0;
    const bool ok = dash == std::string::npos ? ParseWhole(part, a) && ParseWhole(part, b)
                                              : ParseWhole(part.substr(0, dash), a) &&
                                                    ParseWhole(part.substr(dash + 1), b);
    Need(ok, "--level-seeds " + text + ": '" + part + "' is not a seed or a range" + example);
    Need(a <= b, "--level-seeds " + text + ": the range '" + part + "' runs backwards" + example);
    Need(b - a < 100000, "--level-seeds " + text + ": '" + part + "' is over 100000 seeds");
    for (std::uint64_t s = a;; ++s) {
      seeds.push_back(s);
      if (s == b) break;
    }
  }
  return seeds;
}

RandomRunOptions randomCiSet(const std::string& outDir) {
  RandomRunOptions o;
  for (std::uint64_t s = kDefaultFirstSeed; s <= kDefaultLastSeed; ++s) o.levelSeeds.push_back(s);
  o.playSeed = 1;
  o.minutes = 2.0;
  o.outDir = outDir;
  o.jobs = 2;
  o.quiet = true;
  return o;  // strategies empty: all of them
}

std::uint64_t parseSeed(const std::string& text, const std::string& option) {
  std::uint64_t seed = 0;
  Need(ParseWhole(text, seed),
       option + " " + text + ": give a whole number from 0 to 18446744073709551615");
  return seed;
}

std::vector<std::string> parseAvoidanceList(const std::string& text) {
  std::vector<std::string> names;
  for (const std::string& name : SplitCommas(text)) {
    Need(IsAvoidanceName(name), "--avoidance " + text + ": '" + name +
                                    "' is not a strategy; use names from " +
                                    AvoidanceNameList(",") + ", comma-separated");
    Need(std::find(names.begin(), names.end(), name) == names.end(),
         "--avoidance " + text + ": '" + name + "' is listed twice; list each strategy once");
    names.push_back(name);
  }
  return names;
}

std::string randomRunTable(const RandomRunResult& result) {
  std::vector<const SummaryField*> columns;
  for (const SummaryField& f : SummaryFields()) {
    if (f.column) columns.push_back(&f);
  }
  char b[64];
  std::string t = "strategy    runs";
  for (const SummaryField* f : columns) {
    std::snprintf(b, sizeof(b), "  %12s", f->column);
    t += b;
  }
  t += "\n";
  for (const std::string& strategy : result.strategies) {
    const std::vector<const Summary*> runs = SummariesOf(result, strategy);
    std::snprintf(b, sizeof(b), "%-10s %5zu", strategy.c_str(), runs.size());
    t += b;
    for (const SummaryField* f : columns) {
      std::snprintf(b, sizeof(b), "  %12.*f", std::min(f->decimals, 4),
                    Aggregate(*f, runs).primary(*f));
      t += b;
    }
    t += "\n";
  }
  return t;
}

}  // namespace gamecam::game
