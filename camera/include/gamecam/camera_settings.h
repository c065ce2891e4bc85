// Tuning of the game camera: servo stiffness and damping, integration step, pad control rates
// and clamps, projection planes, and one group per avoidance strategy (ray, sphere, swept line
// of sight, viewpoint search) and for the framed subject.
// Every field: default, unit, typical range. Each group says whether it is valid.
#pragma once

namespace gamecam {

/// The thesis's ray correction (4.4, 4.8).
struct RaySettings {
  float margin = 0.3f;       ///< m: a third-person ray hit puts the camera this far in front of
                             ///< the surface (eq. 4.4 + margin); 0 reproduces the thesis;
                             ///< typical 0 .. 1
  float icClearance = 5.0f;  ///< d_offset, m: clearance the isometric camera keeps along its
                             ///< look direction (eqs. 4.5-4.8); typical 1 .. 20
  bool valid() const;
};

/// The thesis's bounding sphere and penalty force (4.4, eqs. 4.9-4.13).
struct SphereSettings {
  float radius = 0.3f;              ///< r_bound, m: bounding sphere around the camera; typical
                                    ///< 0.15 .. 1 (must enclose the near plane: >= ~0.14 m here)
  float penaltyStiffness = 200.0f;  ///< k_penalty, m/s^2: acceleration at full penetration
                                    ///< (eq. 4.13); typical 50 .. 1000
  bool valid() const;
};

/// The swept-sphere line of sight (beyond the thesis; active only while sweeps are reported).
struct LineOfSightSettings {
  float sweepRadius = 0.3f;     ///< m: radius of the desired sweep: the desired position keeps
                                ///< this clearance from geometry; typical 0.2 .. 0.6
  float clampRadius = 0.2f;     ///< m: radius of the current-position sweep; the camera is kept
                                ///< within clampRadius - r_near of its tested line of sight
                                ///< (r_near: the near-plane sphere, ~0.14 m here), so it must
                                ///< exceed r_near; below sweepRadius so a camera at the desired
                                ///< clearance does not graze it; typical 0.16 .. 0.4
  float releaseDelay = 0.8f;    ///< s: a desired distance pulled in by a sweep contact is held
                                ///< this long after the last pull-in (no flicker); typical 0.2 .. 1
  float releaseRate = 4.0f;     ///< m/s: then it grows back at this rate; typical 1 .. 10
  float sweepLookAhead = 0.0f;  ///< s: the current-position sweep ends this much further along
                                ///< the predicted velocity than the predicted next position;
                                ///< typical 0 .. 0.05
  float lookAheadTime = 0.3f;   ///< s: the look-ahead sweep starts where the player's focus
                                ///< will be this much later and ends where the desired
                                ///< position will be (velocities extrapolated); its contact
                                ///< limits the desired distance like the desired sweep's, so
                                ///< the camera pulls in before its line of sight is blocked;
                                ///< 0: no look-ahead; typical 0.2 .. 0.5
  float pullInFrequency = 15.0f;         ///< 1/s: omega of the critically damped spring the
                                         ///< camera's distance limit follows the hysteresis limit
                                         ///< with (the camera is kept within it); typical 10 .. 40
  float pullInMaxAcceleration = 600.0f;  ///< m/s^2: bound on that spring's acceleration (the
                                         ///< largest change of the camera's acceleration a
                                         ///< pull-in causes); typical 200 .. 1500
  float modeBlendTime = 1.0f;  ///< s: with sweeps reported, a switch between third person and
                               ///< isometric pivots the desired position around the player
                               ///< over this time (direction along the great circle, distance
                               ///< linearly, smoothstep in time; the distance limit follows the
                               ///< desired sweep's contact without hysteresis meanwhile, as the
                               ///< line itself turns); 0: the straight flight of the thesis;
                               ///< typical 0.5 .. 2
  bool valid() const;
};

/// The guard (beyond the thesis): the camera's own motion over the next update is swept, and a
/// reported contact becomes a plane the camera does not cross (it slides along it), so it never
/// enters geometry and never jumps out of it.
struct GuardSettings {
  float radius = 0.2f;        ///< m, radius of the motion sweep: it must exceed the near-plane
                              ///< sphere (~0.14 m here) by more than the camera strays from the
                              ///< line it predicted (the margin); typical 0.15 .. 0.4
  float extrapolate = 1.0f;   ///< the sweep goes this many predicted updates' motions further than
                              ///< the next update (the update's motion is not known exactly);
                              ///< typical 0.5 .. 3
  float rescueSpeed = 20.0f;  ///< m/s: a camera found nearer geometry than the radius is moved
                              ///< out along the contact's normal at most this fast (no jump);
                              ///< typical 5 .. 30
  float rescueAcceleration = 150.0f;  ///< m/s^2: the speed of that way out grows at this rate;
                                      ///< typical 50 .. 1000
  float brakeAcceleration = 1500.0f;  ///< m/s^2: a camera flying at a contact the sweep found
                                      ///< faster than the plane could stop within
                                      ///< maxAcceleration slows towards it at most this hard, so
                                      ///< it stops there without a cut (the sweep reaches as far
                                      ///< as it needs to stop); typical 500 .. maxAcceleration
  float maxAcceleration = 3000.0f;    ///< m/s^2: the camera's velocity changes by at most this
                                      ///< much per second between updates outside first person,
                                      ///< whatever corrected it (a cut is over 5,000); typical
                                      ///< 1000 .. 4000
  bool valid() const;
};

/// The subject the camera frames: the player's capsule around the focus point the game passes
/// to update(). The viewpoint search aims at it, probes its visibility and keeps it framed.
struct SubjectSettings {
  float radius = 0.35f;      ///< m, the capsule's radius; typical 0.2 .. 1
  float height = 1.8f;       ///< m, feet to crown (>= 2 radius); typical 1 .. 3
  float focusHeight = 1.2f;  ///< m, the focus point above the feet; typical 0.5 .. height
  bool valid() const;
};

/// The viewpoint search (beyond the thesis): candidate viewpoints around the player, probed by
/// the game a few per update, scored by the shot they give; the camera swings, rises or lowers
/// to the best one, and pulls in only where nothing else is free.
struct ViewpointSearchSettings {
  int probesPerUpdate = 4;       ///< candidate probes published per update (besides the path
                                 ///< and lead probes; fewer when all three would pass
                                 ///< kMaxViewProbes), 1 .. kMaxViewProbes - 2; each costs the
                                 ///< game one sweep and 7 segment tests
  float probeRadius = 0.3f;      ///< m, radius of the probes' sweeps (the clearance a viewpoint
                                 ///< keeps from geometry); typical 0.2 .. 0.6
  float minSeenFraction = 0.7f;  ///< of a probe's sight targets that must be unblocked for a good
                                 ///< shot; typical 0.5 .. 0.9
  float maxScreenHeight = 0.8f;  ///< picture heights the subject may cover (unless the user's own
                                 ///< distance asks for a closer shot); typical 0.5 .. 0.9
  float closeShotSlack = 1.1f;   ///< a closer user distance allows this times its open shot
  float framingMargin = 0.85f;   ///< the search keeps the subject within this fraction of what is
                                 ///< allowed; typical 0.7 .. 1
  float probeMaxAge = 0.5f;      ///< s: a candidate probed longer ago is not chosen; typical
                                 ///< 0.2 .. 1
  float predictionTime = 0.6f;   ///< s: candidates are probed from where the player's focus will
                                 ///< be this much later (its velocity extrapolated, as far as a
                                 ///< path probe finds free), so the camera moves before the shot
                                 ///< turns bad; 0: from the focus itself; typical 0.3 .. 1
  float returnDelay = 0.3f;      ///< s the user's viewpoint must stay good before the camera goes
                                 ///< back to it; typical 0.1 .. 1
  float switchMargin = 0.15f;    ///< cost a new viewpoint must save over the current one to be
                                 ///< chosen (hysteresis); typical 0.05 .. 0.5
  float yawCost = 1.0f;          ///< cost of a 90 deg swing from the user's heading
  float elevationCost = 0.6f;    ///< cost of a 45 deg change of the user's elevation
  float pullInCost = 1.5f;       ///< cost of pulling in all the way (linear in the distance lost)
  float travelCost = 0.3f;       ///< cost per 90 deg between the planned and a new viewpoint
  float swingRate = 150.0f;      ///< deg/s, the planned viewpoint's top angular speed around the
                                 ///< player; typical 60 .. 300
  float swingAcceleration = 1000.0f;  ///< deg/s^2, its angular acceleration; typical 200 .. 2000
  float minElevation = -20.0f;        ///< deg, lowest candidate elevation above the focus
  float maxElevation = 85.0f;         ///< deg, highest candidate elevation (89.9 at most)
  float aimStiffness = 1600.0f;      ///< 1/s^2: the camera's yaw and pitch springs aim at the focus
                                     ///< from where the camera is, with this stiffness (omega^2);
                                     ///< typical 36 .. 6400
  float exitAimStiffness = 6400.0f;  ///< 1/s^2: the same aim on the way out of first person
                                     ///< (the view turns round to the player within ~0.05 s
                                     ///< while the camera leaves the head); typical 400 .. 12800
  float keepOutAcceleration = 500.0f;  ///< m/s^2: a camera nearer the player than a framed shot
                                       ///< moves out at a speed growing at this rate up to the
                                       ///< guard's rescueSpeed, falling at it again before the
                                       ///< end; typical 200 .. 2000
  float modeBlendTime = 0.8f;          ///< s: after a mode switch (and from where the search
                                       ///< starts) the planned distance blends to the new mode's
                                       ///< over this time (smootherstep); typical 0.3 .. 2
  float exitTime = 0.2f;               ///< s: leaving first person, the camera moves out of the
                          ///< player's head (from wherever first person's spring left it)
                          ///< to the planned viewpoint (starting at least 70 deg up, where
                          ///< the head is framed first) on a smootherstep path
                          ///< this long, followed exactly (not by the spring); 0: the
                          ///< spring takes it; typical 0.2 .. 1
  float exitPatience = 0.2f;  ///< s: a way out whose line is blocked too near for a framed shot
                              ///< waits in the head (at most this long in all) until another
                              ///< candidate gives a good shot, then leaves along that one's line
                              ///< (after it, along the best one's if that is freer); 0: it never
                              ///< waits; typical 0.1 .. 0.5
  float enterTime = 0.8f;     ///< s: switching to first person, the camera flies from where it
                              ///< is into the player's head on a smootherstep path this long,
                              ///< followed exactly; 0: the spring takes it; typical 0.3 .. 2
  bool valid() const;
};

/// Tuning of a GameCamera. The defaults give a critically damped camera with a
/// natural frequency of 6 rad/s: no overshoot, within 1 cm of a 5 m step in ~1.4 s.
struct CameraSettings {
  // --- servo unit (thesis 3.5.1): force = stiffness * (desired - current) ---
  float positionStiffness = 36.0f;  ///< k_pos, 1/s^2 (omega^2); typical 9 .. 400
  float yawStiffness = 36.0f;       ///< k_yaw, 1/s^2; typical 9 .. 400
  float pitchStiffness = 36.0f;     ///< k_pitch, 1/s^2; typical 9 .. 400
  float stiffnessScale = 1.0f;      ///< global multiplier of all three stiffnesses (the thesis's
                                    ///< "stiffness"), unitless; typical 0.25 .. 4
  float dampingRatio = 1.0f;        ///< zeta: velocity friction c = 2 * zeta * sqrt(k) per degree
                                    ///< of freedom, unitless; 1 = critical (no overshoot);
                                    ///< typical 0.7 .. 1.5

  // --- leap-frog integration (thesis 3.5.2) ---
  float maxSubstep = 1.0f / 240.0f;  ///< h_max, s: each update is split into equal sub-steps no
                                     ///< longer than this; typical 1/480 .. 1/120
  float maxElapsed = 0.25f;          ///< s: longer updates (a hitch) are capped to this;
                                     ///< typical 0.1 .. 0.5
  bool exactForceImpulse = true;     ///< true: v = v exp(-c h) + F (1 - exp(-c h)) / c, the force
                                     ///< integrated exactly under the friction (frame-rate
                                     ///< invariant lag); false: the literal v = v exp(-c h) + F h

  // --- avoidance strategies (the geometry interface, thesis ch. 4 and beyond) ---
  RaySettings ray;
  SphereSettings sphere;
  LineOfSightSettings lineOfSight;
  ViewpointSearchSettings search;
  GuardSettings guard;
  SubjectSettings subject;

  // --- pad controls (appendix A.2.5), per second, never per frame ---
  float tpcAngleRate = 78.0f;     ///< deg/s at full right-stick y (the thesis's 1.3 deg/frame at
                                  ///< 60 Hz); typical 30 .. 180
  float zoomRate = 25.0f;         ///< m/s while the D-pad is held (thesis); typical 5 .. 50
  float tpcAngleMin = -85.0f;     ///< deg, lowest third-person angle (thesis: -85)
  float tpcAngleMax = 85.0f;      ///< deg, highest third-person angle (thesis: 85)
  float tpcDistanceMin = 1.0f;    ///< m; typical 0.5 .. 3
  float tpcDistanceMax = 100.0f;  ///< m; typical 20 .. 200
  float icDistanceMin = 5.0f;     ///< m; typical 2 .. 20
  float icDistanceMax = 250.0f;   ///< m; typical 100 .. 500

  // --- projection ---
  float nearPlane = 0.1f;    ///< m; typical 0.05 .. 0.5
  float farPlane = 1000.0f;  ///< m; typical 100 .. 10000

  /// Whether every field is finite and in range (setSettings() rejects invalid settings).
  bool valid() const;
};

}  // namespace gamecam
