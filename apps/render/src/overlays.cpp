// Overlay quantities from the committed state of a World.
#include "stuntman/render/overlays.hpp"

#include <algorithm>
#include <cmath>

namespace stuntman::render {

std::vector<int> positionOffsets(const ModelDescription& model) {
  std::vector<int> out;
  int q = 0;
  for (const auto& j : model.joints) {
    out.push_back(q);
    q += jointPositionCount(j.type);
  }
  return out;
}

double groundHeightBelow(const World& world, const Vec3& p) {
  double best = -1e300;
  bool found = false;
  for (const auto& g : world.geometries()) {
    // Walk down the surface normal's y component: for a plane or a gentle terrain, the closest
    // point is (almost) below p; correct it by the slope to stay on the vertical through p.
    const SurfaceSample s = g->sample(p);
    if (!std::isfinite(s.distance) || s.normal.y() <= 1e-3) continue;
    const double height = s.point.y() - (s.normal.x() * (p.x() - s.point.x()) + s.normal.z() * (p.z() - s.point.z())) /
                                            s.normal.y();
    if (std::abs(s.distance) > 1e6) continue;
    best = std::max(best, height);
    found = true;
  }
  return found ? best : 0.0;
}

std::vector<Vec3> convexHullXZ(std::vector<Vec3> pts) {
  // Andrew's monotone chain on (x, z); "counter-clockwise seen from +y" means clockwise in (x, z)
  // since z points toward the viewer's bottom when looking down -y with x to the right.
  std::sort(pts.begin(), pts.end(), [](const Vec3& a, const Vec3& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.z() < b.z());
  });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const Vec3& a, const Vec3& b) {
                          return std::abs(a.x() - b.x()) < 1e-9 && std::abs(a.z() - b.z()) < 1e-9;
                        }),
            pts.end());
  if (pts.size() < 3) return pts;
  // cross > 0: a→b→c turns counter-clockwise in the (z, x) sense, i.e. seen from +y.
  auto cross = [](const Vec3& o, const Vec3& a, const Vec3& b) {
    return (a.z() - o.z()) * (b.x() - o.x()) - (a.x() - o.x()) * (b.z() - o.z());
  };
  std::vector<Vec3> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 1e-12) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 1e-12) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

namespace {

// True if body `b` of `model` counts as a foot: a member of the "feet" group, or, in a model
// without one, a body whose name contains "foot" or "toe".
bool isFoot(const ModelDescription& model, int b) {
  const std::string& name = model.bodies[static_cast<size_t>(b)].name;
  if (const GroupDescription* g = model.group("feet"))
    return std::find(g->bodies.begin(), g->bodies.end(), name) != g->bodies.end();
  return name.find("foot") != std::string::npos || name.find("toe") != std::string::npos;
}

}  // namespace

SceneOverlay computeOverlay(const World& world) {
  SceneOverlay out;
  for (const ContactRecord& c : world.contacts()) {
    out.contacts.push_back({c.point, c.force, c.sliding});
    out.totalContactForce += c.force.norm();
  }
  for (const auto& sysPtr : world.systems()) {
    const System& sys = *sysPtr;
    const ModelDescription* model = sys.model();
    if (!model || sys.bodies.size() != model->bodies.size() || model->bodies.empty()) continue;
    CharacterOverlay ch;
    ch.system = &sys;

    // Whole-body centre of mass and its velocity: mass-weighted means over the bodies.
    for (size_t b = 0; b < model->bodies.size(); ++b) {
      const BodyState& s = sys.bodies[b];
      const double m = model->bodies[b].mass;
      const Vec3 c = s.toWorld(model->bodies[b].com);
      ch.mass += m;
      ch.com += m * c;
      ch.comVelocity += m * s.pointVelocity(c);
    }
    if (ch.mass > 0) {
      ch.com /= ch.mass;
      ch.comVelocity /= ch.mass;
    }
    ch.comGround = Vec3(ch.com.x(), groundHeightBelow(world, ch.com), ch.com.z());

    ch.pelvis = std::max(0, model->bodyIndex("pelvis"));
    const BodyState& pelvis = sys.bodies[static_cast<size_t>(ch.pelvis)];
    ch.pelvisOrigin = pelvis.p;
    ch.facing = pelvis.R.col(0);
    ch.up = pelvis.R.col(1);

    // Support polygon: the foot contacts of this system, dropped onto the ground.
    std::vector<Vec3> feet;
    for (const ContactRecord& c : world.contacts())
      if (c.system == &sys && c.body >= 0 && static_cast<size_t>(c.body) < model->bodies.size() && isFoot(*model, c.body))
        feet.push_back(Vec3(c.point.x(), groundHeightBelow(world, c.point), c.point.z()));
    ch.supportPolygon = convexHullXZ(std::move(feet));

    // Joints at their limits: single-angle DOFs (revolute, prismatic, rot2, rot3) with finite limits.
    const std::vector<int> offsets = positionOffsets(*model);
    if (sys.q.size() == model->positionCount()) {
      for (size_t j = 0; j < model->joints.size(); ++j) {
        const JointDescription& joint = model->joints[j];
        if (joint.type != JointType::Revolute && joint.type != JointType::Prismatic && joint.type != JointType::Rot2 &&
            joint.type != JointType::Rot3)
          continue;
        for (size_t d = 0; d < joint.dofs.size(); ++d) {
          const DofDescription& dof = joint.dofs[d];
          if (dof.upper - dof.lower > 1e6) continue;
          const double q = sys.q[offsets[j] + static_cast<int>(d)];
          const bool lower = q <= dof.lower + kJointLimitMarginRad, upper = q >= dof.upper - kJointLimitMarginRad;
          if (!lower && !upper) continue;
          const int child = model->bodyIndex(joint.child);
          if (child < 0) continue;
          out.jointsAtLimits.push_back({&sys, static_cast<int>(j), static_cast<int>(d),
                                        sys.bodies[static_cast<size_t>(child)].p, upper});
        }
      }
    }
    out.characters.push_back(std::move(ch));
  }
  return out;
}

}  // namespace stuntman::render
