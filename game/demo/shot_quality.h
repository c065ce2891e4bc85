// ShotQuality: the game's judgement of one picture by its content, measured against the level
// itself: is the player seen (17 capsule samples inside the frustum with a clear sight line from
// the near plane), is the camera outside the player, and is the player framed (not too big).
// Metres; screen heights in picture heights (1 = the whole picture).
#pragma once

#include <array>

#include <Eigen/Core>

#include <gamecam/game/collision_world.h>
#include <gamecam/game_camera.h>

namespace gamecam::game {

/// The player's capsule as drawn and judged: feet (bottom, m), radius (m), height feet to
/// crown (m, >= 2 radius).
struct PlayerCapsule {
  Eigen::Vector3f feet{0, 0, 0};
  float radius = 0.35f;
  float height = 1.8f;
};

/// A camera's picture: the eye (m) and its OpenGL view and projection matrices.
struct ShotView {
  Eigen::Vector3f eye{0, 0, 0};
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
};

/// The thresholds of a good shot.
struct ShotRules {
  float minSeenFraction = 0.5f;      ///< of the samples that must be seen
  float maxScreenHeight = 0.8f;      ///< picture heights the player may cover (third person)
  float closeShotSlack = 1.1f;       ///< a closer tpc_distance allows this times its open shot
  float behindScreenHeight = 9.99f;  ///< reported when an end sphere of the capsule reaches the
                                     ///< near plane (the player cannot be framed at all)
};

/// Number of capsule samples judged: 5 on the axis, 5 on each silhouette edge, crown, feet.
constexpr int kShotSamples = 17;

/// The samples of `capsule` as seen from `eye`: 5 points on the axis from the lower to the
/// upper hemisphere's centre (evenly spaced), the same 5 moved 0.9 radius to the left and to
/// the right silhouette edge (horizontally, across the line of sight; across the camera's own
/// right vector `right` when the eye is straight above or below the axis), the crown and the
/// feet. Order: axis, left, right (bottom to top each), crown, feet.
std::array<Eigen::Vector3f, kShotSamples> shotSamples(const PlayerCapsule& capsule,
                                                      const Eigen::Vector3f& eye,
                                                      const Eigen::Vector3f& right);

/// Where the sight line from the eye to `p` enters the picture: its point on the near plane at
/// `nearPlane` m (what lies nearer the eye is clipped away and hides nothing); the eye itself
/// when `p` is not beyond the near plane or nearPlane is 0.
Eigen::Vector3f sightStart(const ShotView& view, const Eigen::Vector3f& p, float nearPlane);

/// Whether world point `p` lies inside the view frustum of `view`: in front of the near plane
/// and within the picture's edges (the far plane is not tested).
bool inFrustum(const ShotView& view, const Eigen::Vector3f& p);

/// The player's extent on the picture from its lowest to its highest point, in picture heights:
/// the vertical extent of the capsule's outline (the hull of its two end spheres' outlines), so
/// a close shot from above, where the head fills the picture, counts as big as it looks;
/// rules.behindScreenHeight when either end sphere reaches the near plane.
float screenHeight(const ShotView& view, const PlayerCapsule& capsule, const ShotRules& rules = {});

/// The screen height a third-person camera at `distance` (m) and `angleDeg` above the focus's
/// horizontal plane gives in open space, looking at `focus` (m) with `projection`.
float openSpaceScreenHeight(const PlayerCapsule& capsule, const Eigen::Vector3f& focus,
                            float distance, float angleDeg, const Eigen::Matrix4f& projection);

/// The largest screen height a third-person shot may have: rules.maxScreenHeight, or
/// rules.closeShotSlack times the open-space shot of the user's own distance when that is
/// closer.
float allowedScreenHeight(const PlayerCapsule& capsule, const Eigen::Vector3f& focus,
                          float tpcDistance, float tpcAngleDeg, const Eigen::Matrix4f& projection,
                          const ShotRules& rules = {});

/// Whether a camera at `eye` (m) is inside the player's capsule or so close that its near plane
/// may cut into it: the eye is nearer to the capsule's surface than `nearRadius` (m, the sphere
/// around the eye that holds the near rectangle, nearPlaneSphereRadius()).
bool eyeInsidePlayer(const Eigen::Vector3f& eye, float nearRadius, const Eigen::Vector3f& feet,
                     float radius, float height);

/// What is wrong with a shot; none when it is good or not judged.
enum ShotFault : unsigned {
  kShotGood = 0,
  kShotUnseen = 1u << 0,  ///< fewer than minSeenFraction of the samples seen
  kShotInside = 1u << 1,  ///< the camera is inside the capsule grown by the near-plane sphere
  kShotClose = 1u << 2,   ///< third person: the player covers more than the allowed height
};

/// The judgement of one frame.
struct ShotQuality {
  bool judged = false;          ///< third person and isometric frames are; first person is not
  float seenFraction = 0.0f;    ///< samples seen / kShotSamples
  float screenHeight = 0.0f;    ///< picture heights, screenHeight()
  float allowedHeight = 0.0f;   ///< picture heights (third person; isometric is not framed)
  unsigned faults = kShotGood;  ///< ShotFault bits; only set when judged
  bool bad() const { return faults != kShotGood; }
};

/// Everything judgeShot() needs besides the world and the picture.
struct ShotSubject {
  PlayerCapsule capsule;
  Eigen::Vector3f focus{0, 0, 0};  ///< m, the point the camera frames
  float nearRadius = 0.0f;         ///< m, the camera's near-plane sphere
  CamMode mode = CamMode::ThirdPerson;
  float tpcDistance = 8.0f;   ///< m, the user's third-person distance
  float tpcAngleDeg = 30.0f;  ///< deg, the user's third-person angle
};

/// Judges the picture `view` of `subject` against `world` (the player is not in it).
ShotQuality judgeShot(const CollisionWorld& world, const ShotView& view, const ShotSubject& subject,
                      const ShotRules& rules = {});

/// "unseen", "inside", "close" joined with '+'; "-" for none.
const char* shotFaultName(unsigned faults);

}  // namespace gamecam::game
