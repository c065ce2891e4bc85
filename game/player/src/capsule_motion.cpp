// CapsuleMotion: ground pass, step-up pass, snap-down and airborne motion of the player's capsule.
#include "capsule_motion.h"

#include <cmath>

#include "slide_move.h"

namespace gamecam::game::detail {
namespace {

const btVector3 kUp(0, 1, 0);
constexpr btScalar kRimOffset = btScalar(0.01);  // m: how far past a rim supports() looks
constexpr btScalar kDegToRad = btScalar(SIMD_PI / 180.0);
constexpr btScalar kStepTolerance = btScalar(5e-4);    // m: a step this much over stepHeight
constexpr btScalar kGroundTolerance = btScalar(1e-3);  // m: Bullet's sweep tolerance
constexpr btScalar kWallTolerance = btScalar(2e-3);    // m: a known wall this much past the skin
constexpr btScalar kSameWall = btScalar(0.9999);       // cosine: normals this close are one wall
constexpr btScalar kLevelNormalY = btScalar(0.9999);   // ground within 0.8 deg of level

btVector3 horizontal(const btVector3& v) { return btVector3(v.x(), 0, v.z()); }

btVector3 clipToPlane(const btVector3& v, const btVector3& n) {
  const btScalar into = v.dot(n);
  return into < 0 ? v - n * into : v;
}

}  // namespace

CapsuleMotion::CapsuleMotion(const btCollisionWorld& world, const PlayerSettings& settings)
    : sweep_(world, settings.radius, settings.height, settings.skinWidth, settings.collisionGroup,
             settings.collisionMask),
      settings_(settings),
      cosMaxSlope_(std::cos(settings.maxSlopeDeg * kDegToRad)),
      tanMaxSlope_(std::tan(settings.maxSlopeDeg * kDegToRad)) {}

void CapsuleMotion::place(const btVector3& feet) {
  feet_ = feet;
  velocity_.setZero();
  onGround_ = false;
  numKnownWalls_ = 0;
  SweepHit up, down;
  const btScalar raised = clearance(sweep_, feet, kUp, settings_.stepHeight, &up);
  const btVector3 top = feet + kUp * raised;
  const btScalar drop = clearance(sweep_, top, -kUp, raised + settings_.stepHeight, &down);
  if (!down.hit) return;
  const btVector3 landing = top - kUp * drop;
  if (!supports(down, landing, &groundNormal_)) return;
  feet_ = landing;
  onGround_ = true;
}

void CapsuleMotion::step(btScalar h, const btVector3& wishVelocity, bool jump) {
  if (onGround_ && jump) {
    onGround_ = false;
    velocity_ = horizontal(wishVelocity) + kUp * settings_.jumpSpeed;
  }
  if (onGround_) {
    stepGround(h, wishVelocity);
  } else {
    numKnownWalls_ = 0;
    stepAir(h, wishVelocity);
  }
}

void CapsuleMotion::stepGround(btScalar h, const btVector3& wishVelocity) {
  velocity_ = horizontal(wishVelocity);
  const btVector3 flat = velocity_ * h;
  // Standing: the feet stay exactly where they are. The level is static, so the ground found
  // when the player stopped is still there.
  const btScalar length = flat.length();
  if (length < btScalar(1e-7)) return;
  // Walk along the ground's plane at the stick's speed: up and down ramps the motion then stays
  // a skin above the surface instead of running into it or off it.
  btVector3 motion = flat - groundNormal_ * flat.dot(groundNormal_);
  const btScalar alongGround = motion.length();
  motion = alongGround > btScalar(1e-7) ? motion * (length / alongGround) : flat;
  btVector3 next;
  if (walk(motion, &next)) {
    feet_ = next;
    return;
  }
  snapDown(next, settings_.snapDistance);
}

bool CapsuleMotion::walk(const btVector3& motion, btVector3* feet) {
  const btVector3 start = feet_;
  // Walls the capsule still stands against take their part of the motion before any sweep.
  btVector3 toSlide = motion;
  std::array<WallContact, 2> touching{};
  int numTouching = 0;
  for (int i = 0; i < numKnownWalls_; ++i) {
    const WallContact& wall = knownWalls_[i];
    if (toSlide.dot(wall.normal) >= 0 || !stillTouches(start, wall)) continue;
    toSlide = slideAlong(toSlide, wall.normal);
    for (int j = 0; j < numTouching; ++j) {
      if (toSlide.dot(touching[j].normal) < 0) toSlide.setZero();  // into a corner
    }
    touching[numTouching++] = wall;
  }
  const SlideResult ground = slideMove(sweep_, start, toSlide, SlideMode::Ground, cosMaxSlope_);
  *feet = ground.feet;
  btScalar lowestWallContactY = ground.lowestWallContactY;
  numKnownWalls_ = 0;
  for (int i = 0; i < numTouching; ++i) {
    knownWalls_[numKnownWalls_++] = touching[i];
    lowestWallContactY = btMin(lowestWallContactY, touching[i].contactY);
  }
  for (int i = 0; i < ground.numWalls && numKnownWalls_ < 2; ++i) {
    bool known = false;
    for (int j = 0; j < numKnownWalls_; ++j) {
      known = known || ground.walls[i].normal.dot(knownWalls_[j].normal) > kSameWall;
    }
    if (!known) knownWalls_[numKnownWalls_++] = ground.walls[i];
  }
  if ((!ground.blockedByWall && numTouching == 0) || settings_.stepHeight <= 0) return false;
  // Only an obstacle touched at most stepHeight above the floor can be a step. (The feet hover
  // a skin above the floor.)
  const btScalar floorY = start.y() - settings_.skinWidth;
  if (lowestWallContactY - floorY > settings_.stepHeight + kStepTolerance) return false;
  const btScalar length = motion.length();
  const btVector3 direction = motion / length;
  const btScalar progress = (ground.feet - start).dot(direction);
  if (progress > length * btScalar(0.999)) return false;
  btVector3 stepped, normal;
  if (!stepUp(start, motion, &stepped, &normal)) return false;
  if ((stepped - start).dot(direction) <= progress + length * btScalar(0.02)) return false;
  *feet = stepped;
  groundNormal_ = normal;
  numKnownWalls_ = 0;
  return true;
}

bool CapsuleMotion::stepUp(const btVector3& start, const btVector3& motion, btVector3* feet,
                           btVector3* groundNormal) const {
  const btScalar skin = settings_.skinWidth;
  const btScalar lift = settings_.stepHeight;
  SweepHit up, down;
  const btScalar raised = clearance(sweep_, start, kUp, lift, &up);
  if (raised < 2 * skin) return false;  // a ceiling right above: no room to step
  const btVector3 top = start + kUp * raised;
  const SlideResult ahead = slideMove(sweep_, top, motion, SlideMode::Flat, cosMaxSlope_);
  const btScalar drop = clearance(sweep_, ahead.feet, -kUp, raised + skin, &down);
  if (!down.hit) return false;  // nothing to stand on at the step's height
  // The feet hover `skin` above the floor they start from: the step's top, measured from that
  // floor, must not exceed stepHeight.
  const btScalar stepRise = down.point.y() - (start.y() - skin);
  if (stepRise > lift + kStepTolerance) return false;
  const btVector3 landing = ahead.feet - kUp * drop;
  btVector3 normal;
  if (!supports(down, landing, &normal)) return false;
  *feet = landing;
  *groundNormal = normal;
  return true;
}

void CapsuleMotion::snapDown(const btVector3& feet, btScalar distance) {
  feet_ = feet;
  if (restsOnGround(feet, &groundNormal_)) {
    onGround_ = true;
    return;
  }
  if (distance > 0) {
    SweepHit hit;
    const btScalar drop = clearance(sweep_, feet, -kUp, distance, &hit);
    if (hit.hit && supports(hit, feet - kUp * drop, &groundNormal_)) {
      feet_ = feet - kUp * drop;
      onGround_ = true;
      return;
    }
  }
  onGround_ = false;  // walked off a ledge or onto a slope too steep: fall (or slide) from here
  numKnownWalls_ = 0;
}

void CapsuleMotion::stepAir(btScalar h, const btVector3& wishVelocity) {
  // Steer toward the stick's velocity while the stick is deflected; with the stick released the
  // body keeps its momentum (a jump's arc, sliding down a steep slope).
  const btVector3 before = horizontal(velocity_);
  const btVector3 wish = horizontal(wishVelocity);
  btVector3 steer = wish.length2() > 0 ? wish - before : btVector3(0, 0, 0);
  const btScalar maxChange = settings_.airAcceleration * h;
  const btScalar change = steer.length();
  if (change > maxChange) steer *= maxChange / change;
  const btVector3 after = before + steer;
  const btScalar riseBefore = velocity_.y();
  const btScalar riseAfter = btMax(riseBefore - settings_.gravity * h, -settings_.maxFallSpeed);
  // Mean velocity over the step: exact for constant acceleration, so a jump's arc does not
  // depend on the step length.
  const btVector3 motion = (before + after) * (h / 2) + kUp * ((riseBefore + riseAfter) * (h / 2));
  const SlideResult air = slideMove(sweep_, feet_, motion, SlideMode::Air, cosMaxSlope_);
  feet_ = air.feet;
  btVector3 velocity = after + kUp * riseAfter;
  for (int i = 0; i < air.numPlanes; ++i) velocity = clipToPlane(velocity, air.planes[i]);
  velocity_ = velocity;
  if (velocity_.y() > 0) return;
  SweepHit hit;
  const btScalar drop = clearance(sweep_, feet_, -kUp, settings_.skinWidth, &hit);
  if (!hit.hit || !supports(hit, feet_ - kUp * drop, &groundNormal_)) return;
  feet_ -= kUp * drop;
  velocity_.setY(0);
  onGround_ = true;
}

bool CapsuleMotion::stillTouches(const btVector3& feet, const WallContact& wall) const {
  const btScalar r = settings_.radius;
  const btScalar y = btMax(feet.y() + r, btMin(feet.y() + settings_.height - r, wall.contactY));
  const btVector3 axis(feet.x(), y, feet.z());
  const btScalar reach = r + settings_.skinWidth + kWallTolerance;
  const RayHit hit = sweep_.ray(axis, axis - wall.normal * reach);
  return hit.hit && hit.normal.dot(wall.normal) > kSameWall;
}

bool CapsuleMotion::restsOnGround(const btVector3& feet, btVector3* normal) const {
  // The sweep that brought the capsule here kept it a skin away from everything, so if a
  // walkable plane lies a skin from the bottom sphere a downward sweep could not move it; a ray
  // down the axis finds that plane. (Near a crest the plane's continuation can pass under the
  // sphere where the surface has already turned away: then the feet hover a little high for a
  // step, until the ray finds the next face.)
  const btScalar skin = settings_.skinWidth;
  const btScalar r = settings_.radius;
  const btScalar reach = (r + skin + kGroundTolerance) / cosMaxSlope_ - r;
  const RayHit ground = sweep_.ray(feet, feet - kUp * reach);
  if (!ground.hit || ground.normal.y() < cosMaxSlope_) return false;
  const btScalar gap = (feet.y() - ground.point.y() + r) * ground.normal.y() - r;
  if (btFabs(gap - skin) > kGroundTolerance) return false;
  *normal = ground.normal;
  return true;
}

bool CapsuleMotion::supports(const SweepHit& hit, const btVector3& feetAtContact,
                             btVector3* faceNormal) const {
  if (hit.normal.y() >= kLevelNormalY) {
    *faceNormal = hit.normal;  // level ground under the axis
    return true;
  }
  if (hit.normal.y() <= 0) return false;
  // A tilted contact normal under the rounded bottom is a sloped face or an edge: the rim of a
  // step or ledge, or a crease. Look just past the contact, away from the capsule's axis, for
  // the face there: walkable, it carries the player and gives the ground's plane; if not, a
  // walkable contact still carries the player (on its own normal) and a steep one does not.
  const bool walkableContact = hit.normal.y() >= cosMaxSlope_;
  const btVector3 bottomCenter = feetAtContact + kUp * settings_.radius;
  btVector3 away = horizontal(hit.point - bottomCenter);
  const btScalar awayLength = away.length();
  if (awayLength > btScalar(1e-4)) {
    away /= awayLength;
    const btVector3 probe = hit.point + away * kRimOffset;
    const btScalar tolerance = kRimOffset * tanMaxSlope_ + btScalar(1e-3);
    const RayHit face = sweep_.ray(probe + kUp * tolerance, probe - kUp * tolerance);
    if (face.hit && face.normal.y() >= cosMaxSlope_) {
      *faceNormal = face.normal;
      return true;
    }
  }
  *faceNormal = hit.normal;
  return walkableContact;
}

}  // namespace gamecam::game::detail
