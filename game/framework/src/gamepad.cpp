// GamePad: the pad source, one per thread.
#include <utility>

#include <gamecam/game/gamepad.h>

namespace gamecam::game {
namespace {

// thread_local: each thread runs its own game with its own pads (gamecam random --jobs plays
// several scripts at once); within a thread it is XNA's one static pad state.
std::shared_ptr<GamePadSource>& InstalledSource() {
  thread_local std::shared_ptr<GamePadSource> source;
  return source;
}

}  // namespace

GamePadState GamePad::GetState(PlayerIndex player, GamePadDeadZone deadZone) {
  const auto& source = InstalledSource();
  if (!source) return GamePadState{};
  const GamePadState raw = source->GetRawState(player);
  if (!raw.IsConnected) return GamePadState{};
  return ApplyDeadZone(raw, deadZone);
}

void GamePad::SetSource(std::shared_ptr<GamePadSource> source) {
  InstalledSource() = std::move(source);
}

std::shared_ptr<GamePadSource> GamePad::Source() { return InstalledSource(); }

void GamePad::BeginFrame(std::int64_t frame) {
  if (const auto& source = InstalledSource()) source->BeginFrame(frame);
}

}  // namespace gamecam::game
