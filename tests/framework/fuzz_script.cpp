// fuzz_script: libFuzzer target for the playthrough-script parser. Any input must give a
// Script or a ScriptError; anything else (a crash, a sanitizer report, another exception) is
// a bug. Valid scripts are also played through SimulatedPad and ScriptEvents.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <gamecam/game/script.h>
#include <gamecam/game/script_events.h>
#include <gamecam/game/simulated_pad.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gamecam::game;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ScriptOptions options;
  // Mostly skip the level check to reach the success path without a level on disk; inputs
  // starting with an odd byte exercise the file-system check too.
  options.checkLevelExists = size > 0 && (data[0] & 1) != 0;
  try {
    const Script script = ParseScript(text, "fuzz.yaml", options);
    SimulatedPad pad(script);
    ScriptEvents events(script);
    const std::int64_t frames = script.frameCount();
    // Every frame of short scripts; a sample of long ones (the pad is random access).
    const std::int64_t step = frames > 4000 ? frames / 4000 : 1;
    std::size_t seen = 0;
    for (std::int64_t f = 0; f < frames; f += step) {
      pad.BeginFrame(f);
      const GamePadState s = pad.GetRawState(PlayerIndex::One);
      if (!s.IsConnected) std::abort();
      seen += events.dueAt(f).size();
    }
    if (step == 1 && seen != events.all().size()) std::abort();
  } catch (const ScriptError& e) {
    // The message must follow FILE:LINE:COLUMN: error: ...; expected ...
    const std::string_view what = e.what();
    if (what.rfind("fuzz.yaml:", 0) != 0 || what.find(": error: ") == std::string_view::npos ||
        what.find("; expected ") == std::string_view::npos || e.line() < 1 || e.column() < 1) {
      std::fprintf(stderr, "malformed message: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
