// Contact and settling (sim.contact "settle"; docs/physics.md "Contact and settling"): the
// body's contact hull (contact_hull.h) against the ground plane y = ground and a static set
// (static_mesh.h), solved after each free Runge-Kutta step of the equations of motion:
//   1. Detection at the step's end: a hull point p (world P = x + R(q) p) touches the ground
//      where P_y - ground < kContactMargin, and a set triangle where its motion in the step,
//      the segment from its place at the step's start to P, ends within kContactMargin of the
//      triangle's plane on the side it came from, the point where it crosses the plane (or
//      P's foot on it) inside the triangle. The side: the side of the triangle's plane the
//      point was on at the step's start; within kSideTolerance of the plane, its front (by
//      its winding: the outside of an outward-wound solid, which the scene's reader makes
//      of a closed set, scene/set-mesh.ts). Triangles are two-sided away from their plane,
//      so a set's winding matters only on it, where it gives one side for every point: a
//      body is never held in a face's plane by contacts from both sides, nor drawn into a
//      solid through its underside.
//      Per hull point the deepest surface and up to two more whose normals differ (a corner)
//      are kept.
//   2. Velocity (sequential impulses, at most kVelocityIterations sweeps, fewer once a sweep
//      changes no impulse by more than kImpulseTolerance m |g| h): each contact's normal
//      impulse lambda_n >= 0 makes the point's normal velocity at least its target: -e v_n
//      for an approach faster than kBounceSpeed (e = sim.restitution), else 0, and for a
//      point still above the surface by gap > 0, -gap / h (it may close the gap in the next
//      step: a speculative contact, which keeps a resting contact set steady). Friction:
//      the tangential impulse that stops the point's sliding, clamped to the disk
//      |lambda_t| <= mu lambda_n (Coulomb, mu = sim.friction). The impulse J at lever arm r
//      (world) changes v by R (m 1 + A)^-1 R^T J and the world angular velocity by
//      R (I + B)^-1 R^T (r x J): the body with the air it carries (rigid_body.h).
//   3. Position (projection, no velocity change): Gauss-Seidel sweeps that move and turn the
//      body, with the same inverse masses, lifting each contact's point that is below its
//      surface to kSkin above it, until a sweep finds none below (or kPositionIterations), so no hull point ends a step below a surface
//      by more than the projection's residual (far under 1 mm).
// The aerodynamic loads act throughout (they are in the free step), so wind can slide or lift
// a body that touches. At rest: RestClock.
#pragma once

#include <vector>

#include "sim/contact_hull.h"
#include "sim/rigid_body.h"
#include "sim/static_mesh.h"

namespace hedgehog {

constexpr double kContactMargin = 1e-3;   // m: speculative contacts this far above a surface
constexpr double kSideTolerance = 5e-4;   // m: within this of a triangle's plane, its front
constexpr double kSkin = 1e-6;            // m: the projection leaves contacts this far above
constexpr double kBounceSpeed = 0.05;     // m/s: slower approaches do not bounce
constexpr int kVelocityIterations = 24;
constexpr double kImpulseTolerance = 1e-2;  // of m |g| h: a sweep changing less ends the solve
constexpr int kPositionIterations = 8;
constexpr double kTouching = 1e-4;        // m: a contact this close after the step touches

struct ContactMaterial {
  double friction = 0.5;     // mu, Coulomb
  double restitution = 0;    // e, of the normal approach speed
};

// What a body meets: the ground plane y = ground and, where not null, a set (not owned).
struct ContactSurfaces {
  double ground = 0;
  const StaticMesh* set = nullptr;
};

// What one resolve found, for the rest rule and tests.
struct ContactReport {
  int contacts = 0;        // hull-point contacts (speculative ones included)
  int touching = 0;        // of them, those within kTouching of their surface after the step
  bool supported = false;  // the centre of mass is over the touching points (see RestClock)
  double depth = 0;        // m: the deepest any contact's point is left below its surface
};

class ContactSolver {
 public:
  ContactSolver(ContactHull hull, ContactSurfaces surfaces, ContactMaterial material);

  const ContactHull& hull() const { return hull_; }

  // After a free step of size h from `before` to `after` (both at the body's parameters):
  // detection at `after`, impulses on after.v and after.w, projection of after.x and after.q.
  ContactReport resolve(const BodyParams& body, const State& before, State& after, double h);

  // A state whose hull starts below a surface pushed out of it (no velocity change): the start
  // of a run, as a step from `y` to itself.
  void project_out(const BodyParams& body, State& y);

  // m: how far the hull's deepest point is below the ground or under a set triangle that faces
  // up by its winding (n_y > 0.2: the top of an outward-wound solid), within 0.1 m of it
  // (0 when none is), at y: the check tests make of every frame.
  double depth_below(const State& y) const;

 private:
  struct Contact {
    int point = 0;
    Vec3 normal = Vec3::UnitY();   // world, out of the surface
    Vec3 on_plane = Vec3::Zero();  // a point of the surface's plane
    double gap = 0;                // signed height above the plane at detection
    Vec3 r = Vec3::Zero();         // world lever arm R p
    double k_n = 0;                // n . K n, K the point's inverse effective mass (world)
    Eigen::Matrix2d kt_inv = Eigen::Matrix2d::Identity();  // (K in the tangent plane)^-1
    Vec3 t1 = Vec3::UnitX(), t2 = Vec3::UnitZ();  // tangent basis
    double target = 0;             // normal velocity target
    double lambda_n = 0;
    double lambda_t1 = 0, lambda_t2 = 0;
  };
  void detect(const State& before, const State& after);
  void add_set_hits(int point, const Vec3& from, const Vec3& to);
  bool supported(const Vec3& down, const State& y) const;
  void project(const BodyParams& body, State& y);

  ContactHull hull_;
  ContactSurfaces surfaces_;
  ContactMaterial material_;
  std::vector<Contact> contacts_;  // scratch of one resolve
  std::vector<int> near_;          // the set's triangles near the body in this step
};

// The rest rule: a body is still in a step where it touches (report.touching > 0), its centre
// of mass is over the polygon of its touching points (report.supported; a body balanced on an
// edge or a point is not at rest) and no hull point moves faster than kRestSpeed
// (|v| + |omega| radius <= kRestSpeed). It rests once it has been still for kRestTime without
// a break.
constexpr double kRestSpeed = 0.005;  // m/s
constexpr double kRestTime = 0.5;     // s

class RestClock {
 public:
  void step(const ContactReport& report, const State& y, double radius, double h);
  double still() const { return still_; }
  bool resting() const { return still_ >= kRestTime - 1e-9; }

 private:
  double still_ = 0;
};

}  // namespace hedgehog
