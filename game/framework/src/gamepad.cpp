// GamePad: the process-wide pad source.
#include <utility>

#include <gamecam/game/gamepad.h>

namespace gamecam::game {
namespace {

std::shared_ptr<GamePadSource>& InstalledSource() {
  static std::shared_ptr<GamePadSource> source;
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
