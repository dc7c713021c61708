// Contact and settling: detection, sequential impulses, projection, the rest rule (maths in
// the header).
#include "sim/contact.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hedgehog {

namespace {

// The cross-product matrix [r]x: [r]x a = r x a.
Mat3 cross_matrix(const Vec3& r) {
  Mat3 m;
  m << 0, -r[2], r[1], r[2], 0, -r[0], -r[1], r[0], 0;
  return m;
}

// Two unit vectors completing n to an orthonormal basis.
void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 a = std::abs(n[0]) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = n.cross(a).normalized();
  t2 = n.cross(t1);
}

// The unit direction gravity pulls along (for the support test).
Vec3 down_of(const BodyParams& body) {
  const double g = body.gravity.norm();
  return g > 0 ? Vec3(body.gravity / g) : Vec3(0, -1, 0);
}

// q turned by the world rotation vector theta: exp(theta) (x) q.
Quat turned(const Quat& q, const Vec3& theta) {
  const double angle = theta.norm();
  if (angle == 0) return q;
  const Vec3 axis = theta / angle;
  const double s = std::sin(angle / 2), c = std::cos(angle / 2);
  const Vec3 v = q.head<3>();
  Quat out;
  out.head<3>() = c * v + q[3] * s * axis + (s * axis).cross(v);
  out[3] = c * q[3] - s * axis.dot(v);
  return out / out.norm();
}

// Whether c (on the triangle's plane) is inside the triangle, edges included to 1e-9 m.
bool inside(const StaticMesh::Triangle& t, const Vec3& c) {
  const Vec3* v[3] = {&t.a, &t.b, &t.c};
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = *v[(k + 1) % 3] - *v[k];
    if (e.cross(c - *v[k]).dot(t.normal) < -1e-9 * e.norm()) return false;
  }
  return true;
}

// Signed distance (twice the area) of 2-D point p from the directed line a -> b, over |b - a|.
double side(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = b - a;
  const double len = e.norm();
  if (len == 0) return -(p - a).norm();
  return (e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0])) / len;
}

}  // namespace

ContactSolver::ContactSolver(ContactHull hull, ContactSurfaces surfaces,
                             ContactMaterial material)
    : hull_(std::move(hull)), surfaces_(surfaces), material_(material) {
  contacts_.reserve(hull_.points.size() * 2);
}

void ContactSolver::add_set_hits(int point, const Vec3& from, const Vec3& to) {
  const StaticMesh& set = *surfaces_.set;
  Box query;
  query.add(from);
  query.add(to);
  const double reach = kContactMargin + kSideTolerance;
  query.lo.array() -= reach;
  query.hi.array() += reach;
  // Up to three hits for this point: the deepest first, others only with a differing normal.
  Contact hits[3];
  int count = 0;
  for (const int i : near_) {
    const StaticMesh::Triangle& t = set.triangle(i);
    if (!set.box(i).meets(query)) continue;
    const double s_from = (from - t.a).dot(t.normal);
    const double s_to = (to - t.a).dot(t.normal);
    // The side it came from; on the plane, the front (winding): one side for every point.
    const double sigma = std::abs(s_from) > kSideTolerance && s_from < 0 ? -1 : 1;
    const double g_from = sigma * s_from, g_to = sigma * s_to;
    if (g_to >= kContactMargin || g_from < -kSideTolerance) continue;
    const Vec3 c = (g_from > 0 && g_to < 0) ? Vec3(from + (g_from / (g_from - g_to)) * (to - from))
                                           : Vec3(to - s_to * t.normal);
    if (!inside(t, c)) continue;
    Contact hit;
    hit.point = point;
    hit.normal = sigma * t.normal;
    hit.on_plane = t.a;
    hit.gap = g_to;
    bool merged = false;
    for (int k = 0; k < count && !merged; ++k) {
      if (hits[k].normal.dot(hit.normal) > 0.9) {
        if (hit.gap < hits[k].gap) hits[k] = hit;
        merged = true;
      }
    }
    if (!merged && count < 3) hits[count++] = hit;
  }
  for (int k = 0; k < count; ++k) contacts_.push_back(hits[k]);
}

void ContactSolver::detect(const State& before, const State& after) {
  contacts_.clear();
  const Mat3 r0 = rotation_matrix(before.q), r1 = rotation_matrix(after.q);
  const double reach = hull_.radius + kContactMargin;
  const bool near_ground = std::min(before.x[1], after.x[1]) - reach < surfaces_.ground;
  // The set's triangles near the body's motion in this step: one query of the hierarchy,
  // then each hull point tests these only.
  near_.clear();
  if (surfaces_.set) {
    Box body;
    body.add(before.x);
    body.add(after.x);
    body.lo.array() -= reach + kSideTolerance;
    body.hi.array() += reach + kSideTolerance;
    if (body.meets(surfaces_.set->bounds()))
      surfaces_.set->for_each_near(body, [&](int i) { near_.push_back(i); });
  }
  const bool near_set = !near_.empty();
  if (!near_ground && !near_set) return;
  for (int i = 0; i < int(hull_.points.size()); ++i) {
    const Vec3& p = hull_.points[std::size_t(i)];
    const Vec3 to = after.x + r1 * p;
    if (near_ground) {
      const double gap = to[1] - surfaces_.ground;
      if (gap < kContactMargin) {
        Contact c;
        c.point = i;
        c.normal = Vec3::UnitY();
        c.on_plane = Vec3(0, surfaces_.ground, 0);
        c.gap = gap;
        contacts_.push_back(c);
      }
    }
    if (near_set) add_set_hits(i, before.x + r0 * p, to);
  }
}

ContactReport ContactSolver::resolve(const BodyParams& body, const State& before, State& after,
                                     double h) {
  ContactReport report;
  const Vec3 down = down_of(body);
  detect(before, after);
  if (contacts_.empty()) return report;
  report.contacts = int(contacts_.size());

  const Mat3 rot = rotation_matrix(after.q);
  const Mat3 mass_inv = rot * body.moving_mass_inv * rot.transpose();
  const Mat3 inertia_inv = rot * body.moving_inertia_inv * rot.transpose();
  Vec3 v = after.v;
  Vec3 w = rot * after.w;  // world angular velocity
  const double mu = material_.friction, e = material_.restitution;
  for (Contact& c : contacts_) {
    c.r = rot * hull_.points[std::size_t(c.point)];
    const Mat3 rx = cross_matrix(c.r);
    const Mat3 k = mass_inv - rx * inertia_inv * rx;
    c.k_n = c.normal.dot(k * c.normal);
    tangents(c.normal, c.t1, c.t2);
    Eigen::Matrix2d kt;
    kt << c.t1.dot(k * c.t1), c.t1.dot(k * c.t2), c.t2.dot(k * c.t1), c.t2.dot(k * c.t2);
    c.kt_inv = kt.inverse();
    const double vn = c.normal.dot(v + w.cross(c.r));
    const bool bounce = e > 0 && vn < -kBounceSpeed && c.gap + vn * h < 0;
    c.target = bounce ? -e * vn : (c.gap > 0 ? -c.gap / h : 0.0);
  }
  const auto apply = [&](const Contact& c, const Vec3& impulse) {
    v += mass_inv * impulse;
    w += inertia_inv * c.r.cross(impulse);
  };
  // Sweeps until no impulse changes by more than kImpulseTolerance of the impulse gravity
  // gives the body in one step (or kVelocityIterations sweeps).
  const double settled = kImpulseTolerance * body.mass * std::max(body.gravity.norm(), 1.0) * h;
  for (int it = 0; it < kVelocityIterations; ++it) {
    double largest = 0;
    for (Contact& c : contacts_) {
      // Friction first, bounded by the normal impulse of the previous sweep.
      if (mu > 0 && c.lambda_n > 0) {
        const Vec3 u = v + w.cross(c.r);
        const Eigen::Vector2d ut(c.t1.dot(u), c.t2.dot(u));
        const Eigen::Vector2d old(c.lambda_t1, c.lambda_t2);
        Eigen::Vector2d next = old - c.kt_inv * ut;
        const double limit = mu * c.lambda_n;
        if (next.norm() > limit) next *= limit / next.norm();
        const Eigen::Vector2d d = next - old;
        c.lambda_t1 = next[0];
        c.lambda_t2 = next[1];
        apply(c, d[0] * c.t1 + d[1] * c.t2);
        largest = std::max(largest, d.norm());
      }
      const double vn = c.normal.dot(v + w.cross(c.r));
      const double next = std::max(0.0, c.lambda_n + (c.target - vn) / c.k_n);
      const double d = next - c.lambda_n;
      c.lambda_n = next;
      if (d != 0) apply(c, d * c.normal);
      largest = std::max(largest, std::abs(d));
    }
    if (largest <= settled) break;
  }
  after.v = v;
  after.w = rot.transpose() * w;

  project(body, after);
  const Mat3 rot_after = rotation_matrix(after.q);
  for (const Contact& c : contacts_) {
    const Vec3 at = after.x + rot_after * hull_.points[std::size_t(c.point)];
    const double gap = c.normal.dot(at - c.on_plane);
    report.depth = std::max(report.depth, -gap);
    if (gap <= kTouching) ++report.touching;
  }
  report.supported = report.touching > 0 && supported(down, after);
  return report;
}

// Gauss-Seidel sweeps over the contacts at the pose y, each moving the body by the
// pseudo-impulse that lifts its point, where it is below its plane, to kSkin above it; within a sweep the points
// move by the linearised motion (dx + theta x r), the pose is turned once per sweep.
void ContactSolver::project(const BodyParams& body, State& y) {
  for (int it = 0; it < kPositionIterations; ++it) {
    const Mat3 rot = rotation_matrix(y.q);
    const Mat3 mass_inv = rot * body.moving_mass_inv * rot.transpose();
    const Mat3 inertia_inv = rot * body.moving_inertia_inv * rot.transpose();
    Vec3 dx = Vec3::Zero(), theta = Vec3::Zero();
    bool moved = false;
    for (const Contact& c : contacts_) {
      const Vec3 r = rot * hull_.points[std::size_t(c.point)];
      const double gap = c.normal.dot(y.x + r + dx + theta.cross(r) - c.on_plane);
      if (gap >= 0) continue;  // not below: left as it is (a point below is lifted to kSkin)
      const Vec3 arm = r.cross(c.normal);
      const double k_n = c.normal.dot(mass_inv * c.normal) + arm.dot(inertia_inv * arm);
      const double lambda = (kSkin - gap) / k_n;
      dx += mass_inv * c.normal * lambda;
      theta += inertia_inv * arm * lambda;
      moved = true;
    }
    if (!moved) return;
    y.x += dx;
    y.q = turned(y.q, theta);
  }
}

void ContactSolver::project_out(const BodyParams& body, State& y) {
  const State before = y;
  detect(before, y);
  if (!contacts_.empty()) project(body, y);
}

double ContactSolver::depth_below(const State& y) const {
  const Mat3 rot = rotation_matrix(y.q);
  double depth = 0;
  for (const Vec3& p : hull_.points) {
    const Vec3 at = y.x + rot * p;
    depth = std::max(depth, surfaces_.ground - at[1]);
    if (!surfaces_.set) continue;
    // The set: under an upward-facing triangle (by its winding: a solid's top), within 0.1 m.
    Box query;
    query.add(at);
    query.lo.array() -= 0.1;
    query.hi.array() += 0.1;
    surfaces_.set->for_each_near(query, [&](int i) {
      const StaticMesh::Triangle& t = surfaces_.set->triangle(i);
      const double s = (at - t.a).dot(t.normal);
      if (t.normal[1] > 0.2 && s < 0 && s > -0.1 && inside(t, at - s * t.normal))
        depth = std::max(depth, -s);
    });
  }
  return depth;
}

// The centre of mass over the touching points: projected along gravity on a plane, the
// touching points' convex hull (monotone chain) holds it at least 5% of the hull's radius
// inside its edges. A hull of one point (no mesh) is supported wherever it touches.
bool ContactSolver::supported(const Vec3& down, const State& y) const {
  if (hull_.points.size() < 3) return true;
  Vec3 e1, e2;
  tangents(down, e1, e2);
  const Mat3 rot = rotation_matrix(y.q);
  std::vector<Eigen::Vector2d> pts;
  for (const Contact& c : contacts_) {
    const Vec3 at = y.x + rot * hull_.points[std::size_t(c.point)];
    if (c.normal.dot(at - c.on_plane) > kTouching) continue;
    pts.emplace_back(e1.dot(at), e2.dot(at));
  }
  if (pts.size() < 3) return false;
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // counter-clockwise, last point = first dropped
  if (hull.size() < 3) return false;
  const Eigen::Vector2d com(e1.dot(y.x), e2.dot(y.x));
  const double margin = 0.05 * hull_.radius;
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (side(hull[i], hull[(i + 1) % hull.size()], com) < margin) return false;
  return true;
}

void RestClock::step(const ContactReport& report, const State& y, double radius, double h) {
  const bool still = report.touching > 0 && report.supported &&
                     y.v.norm() + y.w.norm() * radius <= kRestSpeed;
  still_ = still ? still_ + h : 0;
}

}  // namespace hedgehog
