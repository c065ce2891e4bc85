// The camera's own model of a shot, without geometry: the subject's capsule around the focus,
// the sight targets a view probe asks about, the subject's height in the picture from a
// viewpoint aiming at the focus, and whether a viewpoint lies inside the subject.
// Metres; screen heights in picture heights.
#pragma once

#include <Eigen/Core>

#include "gamecam/camera_settings.h"

namespace gamecam::detail {

/// The framed subject: a vertical capsule (SubjectSettings) placed at the focus.
struct Subject {
  Eigen::Vector3d focus{0, 0, 0};  ///< m
  Eigen::Vector3d feet{0, 0, 0};   ///< m, the capsule's bottom
  double radius = 0.35;            ///< m
  double height = 1.8;             ///< m, feet to crown
};

/// The subject whose focus is `focus`.
Subject subjectAt(const Eigen::Vector3d& focus, const SubjectSettings& settings);

/// Number of sight targets of a probe: the feet, three points on the axis (the lower and upper
/// hemisphere's centres and between them), the crown, and the two silhouette edges (0.9 radius
/// across the line of sight) at mid height.
constexpr int kSightTargets = 7;

/// The sight targets of `subject` seen from `eye`, written to out[0 .. kSightTargets).
void sightTargets(const Subject& subject, const Eigen::Vector3d& eye, Eigen::Vector3f* out);

/// The perspective the camera frames with: tan of half the vertical field of view, near plane.
struct Lens {
  double tanHalfFovY = 0.4663077;  ///< tan(25 deg)
  double nearPlane = 0.1;          ///< m
};

/// The subject's extent in picture heights seen from `eye` aiming at its focus (above its feet,
/// as subjectAt() puts it): the vertical extent of its capsule's outline (the hull of the two end
/// spheres' outlines), so a close shot from above, where the head fills the picture, counts as
/// big as it looks; `behind` when an end sphere reaches the near plane.
double screenHeightFrom(const Subject& subject, const Eigen::Vector3d& eye, const Lens& lens,
                        double behind = 9.99);

/// The screen height of the third-person shot at `distance` (m) and `angleDeg` above the focus's
/// horizontal plane in open space (aiming at the focus).
double openShotHeight(const Subject& subject, double distance, double angleDeg, const Lens& lens);

/// Whether `eye` lies inside the subject's capsule grown by `nearRadius` (m).
bool insideSubject(const Subject& subject, const Eigen::Vector3d& eye, double nearRadius);

/// A distance (m) from the focus at and beyond which every eye `subject.focus + u * distance`
/// (`u` a unit vector, any direction) is proven, with room for rounding, to lie outside the
/// subject grown by `nearRadius` (insideSubject() false) and to see it at most `limit` picture
/// heights tall (screenHeightFrom() <= limit); infinity when nothing is proven. A shortcut for
/// callers that test many viewpoints: the same answers without evaluating the two.
double surelyFramedFrom(const Subject& subject, const Lens& lens, double limit, double nearRadius);

/// surelyFramedFrom() for calls in a row (the search's, every update): the same values, the
/// bisection for its bound redone only when the subject's proportions, the lens or the limit
/// change.
class SurelyFramed {
 public:
  double from(const Subject& subject, const Lens& lens, double limit, double nearRadius);

 private:
  bool known_ = false;
  double a_ = 0.0, b_ = 0.0, r_ = 0.0, k_ = 0.0;  // the bound's inputs (m, m, m, tan-heights)
  double root_ = 0.0;                             // m, where the bound meets k
};

}  // namespace gamecam::detail
