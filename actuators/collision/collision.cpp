// `collision`: penalty collisions between the collision shapes of systems (pairs of systems and
// each system with itself), the paper's Collision actuator (Faloutsos et al. 2001, §2: "a penalty
// method that corrects geometry interpenetration using spring-and-damper forces").
//
// Detection (afterStep, committed state, once per step) uses FCL 0.7 (Pan, Chitta & Manocha,
// ICRA 2012): every shape is an fcl::CollisionObject (Sphere, Capsule, Box, or a BVH of a glTF
// mesh's triangles) in one DynamicAABBTreeCollisionManager, so the broad phase costs about
// O(n log n) for n shapes; each overlapping candidate pair that passes the filter below goes to
// fcl::collide with contact information (up to `contacts_per_pair` points, each with a normal n
// from shape 1 to shape 2, a position x and a penetration depth d0).
//
// Filter: two shapes of different systems collide when that pair of systems is listed (`pairs`,
// or every pair of this actuator's systems when none is). Shapes of one system collide
// (`self_collision`) unless their bodies are the same, parent and child (adjacent, they share a
// joint), or already overlapping in the starting state (a thigh capsule inside the pelvis box is
// modelling, not a collision); those pairs are logged once.
//
// Early-out: without self-collision only shapes of different systems can collide, so when no
// allowed pair of systems has overlapping bounds (the union of its shapes' AABBs, the boxes the
// broad phase tests) the broad phase cannot report a candidate: it is neither updated nor
// traversed (its update, a rebalancing of the whole tree, was most of this actuator's cost).
// The tree's shape, and so the order in which it reports pairs, then depends on which steps
// updated it; the results do not: each pair is queried with its shapes in index order and the
// contacts are sorted by (shape pair, FCL's order within the pair) before they are used. (Only
// when more than max_contacts points are found does the tree's order pick which are kept.)
// Before that, a cheaper conservative test on each shape's bounding sphere (spheresMayTouch)
// spares even moving the FCL objects while the systems are far apart.
//
// Response (exert, every stage, no allocation): each stored contact holds the point x in both
// bodies' frames (local_1, local_2: the same material point of each body at detection). At a
// stage with the bodies at X_1, X_2:
//   depth   d = d0 + (X_1 local_1 - X_2 local_2)·n      (body 1 moving along n goes deeper)
//   v_rel   = v_1(point) - v_2(point),  v_n = -v_rel·n  (> 0 separating, for normalForce)
//   F_n     = normalForce(d, v_n),  F_t = frictionForce(0, v_t, F_n) (damped Coulomb, no anchor)
//   body 1 gets -F_n n + F_t at its point, body 2 the opposite, so momentum is conserved when
//   both are integrated together.
// A contact found at the end of one step acts from the next one: a new collision starts at most
// v·h deep (2.5 mm at 5 m/s with h = 0.5 ms). Friction between bodies has no anchor spring
// (contacts are re-detected every step and carry no identity), so a body resting on another
// creeps slowly at c_t v_t = mu F_n instead of sticking; see docs/contact.md.
//
// Layered simulation (§5.3 of the paper): when the two systems belong to different simulators,
// a stage of one sees the other at its committed state (World: a system not in the stage is not
// in stage.find()), so each side computes its own force from its own view and only its own side
// is applied. The loads then lag by up to one step and are equal and opposite only to O(h).
#include "penalty_contact.hpp"

#include "stuntman/plugin.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <set>
#include <utility>

#include "mesh_loading.hpp"

namespace stuntman::contact {

namespace {

// One collision shape of one body.
struct ShapeRef {
  int target = -1;  // index in targets_
  int body = -1;
  std::string label;  // "thigh_l.capsule0"
  Eigen::Isometry3d X_body_shape = Eigen::Isometry3d::Identity();
  std::unique_ptr<fcl::CollisionObjectd> object;
  // A sphere around the shape (body frame centre, radius): FCL's world AABB of the shape lies in
  // the cube around it (CollisionObject::computeAABB).
  Vec3 boundCentre = Vec3::Zero();
  double boundRadius = 0.0;
};

struct Target {
  System* system = nullptr;
  std::vector<int> parent;             // parent body per body, -1 for the root
  std::set<std::pair<int, int>> skip;  // body pairs (lo, hi) that never collide with each other
  // Every shape's bounding cube lies within `reach` of body `root`'s origin, whatever the
  // posture (infinite for a prismatic joint or several roots): two systems farther apart than
  // their reaches cannot touch, whatever their shapes (spheresMayTouch's first test).
  int root = 0;
  double reach = std::numeric_limits<double>::infinity();
};

// One contact point between two bodies, as found on the committed state.
struct StoredContact {
  int shape1 = -1, shape2 = -1;
  int order = 0;                // index among the contacts FCL returned for this shape pair
  Vec3 normal = Vec3::UnitY();  // from shape 1 to shape 2
  Vec3 local1 = Vec3::Zero(), local2 = Vec3::Zero();
  double depth = 0.0;
  Vec3 point = Vec3::Zero();
  Vec3 force1 = Vec3::Zero();  // on body 1 at the committed state, for the records
};

class Collision : public Actuator {
 public:
  void configure(const Params& p) override {
    settings_.normalStiffness = p.getDouble("stiffness");
    settings_.normalDamping = p.getDouble("damping");
    settings_.tangentDamping = p.getDouble("friction_damping");
    settings_.tangentStiffness = 0.0;
    settings_.friction = p.getDouble("friction");
    selfCollision_ = p.getBool("self_collision");
    perPair_ = p.getInt("contacts_per_pair");
    maxContacts_ = static_cast<size_t>(p.getInt("max_contacts"));
    pairNames_ = p.getStrings("pairs");
    logContacts_ = p.getBool("log_contacts");
  }

  void init(World& world) override {
    // Systems: this actuator's, or every system with a model.
    std::vector<System*> list = systems;
    if (list.empty())
      for (const auto& s : world.systems()) list.push_back(s.get());
    targets_.clear();
    for (System* s : list)
      if (s->model()) targets_.push_back({s, parents(*s->model()), {}});
    // Pairs of systems: "a:b" entries, or all pairs of the list.
    const size_t n = targets_.size();
    allowed_.assign(n * n, false);
    if (pairNames_.empty()) {
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) allowed_[i * n + j] = i != j;
    } else {
      for (const std::string& pair : pairNames_) {
        const size_t colon = pair.find(':');
        const int a = colon == std::string::npos ? -1 : targetIndex(pair.substr(0, colon));
        const int b = colon == std::string::npos ? -1 : targetIndex(pair.substr(colon + 1));
        if (a < 0 || b < 0)
          throw SceneError(params().where("pairs"), "expected 'system_a:system_b' naming this actuator's systems, found '" +
                                                        pair + "'");
        allowed_[static_cast<size_t>(a) * n + static_cast<size_t>(b)] = true;
        allowed_[static_cast<size_t>(b) * n + static_cast<size_t>(a)] = true;
      }
    }
    // Shapes and the broad phase.
    shapes_.clear();
    for (size_t t = 0; t < n; ++t) addShapes(static_cast<int>(t));
    for (size_t t = 0; t < n; ++t) setReach(targets_[t], static_cast<int>(t));
    manager_ = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
    for (ShapeRef& s : shapes_) manager_->registerObject(s.object.get());
    manager_->setup();
    contacts_.reserve(maxContacts_);
    systemBounds_.assign(n, fcl::AABBd());
    sphereLo_.assign(n, Vec3::Zero());
    sphereHi_.assign(n, Vec3::Zero());
    excludedInitial_ = false;
  }

  void exert(World&, Stage& stage) override {
    for (const StoredContact& c : contacts_) {
      const ShapeRef& s1 = shapes_[static_cast<size_t>(c.shape1)];
      const ShapeRef& s2 = shapes_[static_cast<size_t>(c.shape2)];
      SystemStage* st1 = stage.find(targets_[static_cast<size_t>(s1.target)].system);
      SystemStage* st2 = stage.find(targets_[static_cast<size_t>(s2.target)].system);
      if (!st1 && !st2) continue;
      // Each body at the stage state if it is integrated here, else at its committed state.
      const BodyState& b1 = st1 ? st1->bodies[static_cast<size_t>(s1.body)] : committed(s1);
      const BodyState& b2 = st2 ? st2->bodies[static_cast<size_t>(s2.body)] : committed(s2);
      Vec3 p1, f1;
      if (!contactForce(c, b1, b2, p1, f1)) continue;
      if (st1) st1->wrenches[static_cast<size_t>(s1.body)].addForceAt(p1, f1);
      if (st2) st2->wrenches[static_cast<size_t>(s2.body)].addForceAt(b2.toWorld(c.local2), -f1);
    }
  }

  void afterStep(World& world) override {
    if (shapes_.empty()) return;
    // Systems far apart (a parked ball): nothing to detect, and no FCL object needs moving.
    if (!selfCollision_ && !spheresMayTouch()) {
      if (!excludedInitial_) excludeInitialOverlaps(world);
      contacts_.clear();
      return;
    }
    for (ShapeRef& s : shapes_) {
      const BodyState& b = committed(s);
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = b.R;
      X.translation() = b.p;
      s.object->setTransform(X * s.X_body_shape);
      s.object->computeAABB();
    }
    const bool mayTouch = selfCollision_ || systemsMayTouch();
    if (mayTouch || !excludedInitial_) manager_->update();
    if (!excludedInitial_) excludeInitialOverlaps(world);
    if (mayTouch) detect();
    else contacts_.clear();
    // Publish: one record per body, the normal pointing to that body.
    for (StoredContact& c : contacts_) {
      const ShapeRef& s1 = shapes_[static_cast<size_t>(c.shape1)];
      const ShapeRef& s2 = shapes_[static_cast<size_t>(c.shape2)];
      Vec3 p1;
      if (!contactForce(c, committed(s1), committed(s2), p1, c.force1)) c.force1.setZero();
      System* sys1 = targets_[static_cast<size_t>(s1.target)].system;
      System* sys2 = targets_[static_cast<size_t>(s2.target)].system;
      // A sleeping system is in no stage: the collision wakes it (it feels the load from the next
      // step; the other side's load acted already, from its committed state).
      sys1->asleep = sys2->asleep = false;
      const bool sliding = false;
      world.contacts().push_back(ContactRecord{sys1, s1.body, s1.label.c_str(), c.point, -c.normal, c.force1, sliding,
                                               this, sys2});
      world.contacts().push_back(ContactRecord{sys2, s2.body, s2.label.c_str(), c.point, c.normal, -c.force1, sliding,
                                               this, sys1});
    }
    if (logContacts_ && !contacts_.empty()) {
      std::string text = std::to_string(contacts_.size()) + " collisions";
      char line[256];
      for (const StoredContact& c : contacts_) {
        const ShapeRef& s1 = shapes_[static_cast<size_t>(c.shape1)];
        const ShapeRef& s2 = shapes_[static_cast<size_t>(c.shape2)];
        std::snprintf(line, sizeof line, "\n  %s.%s / %s.%s depth %.4f m, F = (%.2f, %.2f, %.2f) N",
                      targets_[static_cast<size_t>(s1.target)].system->name().c_str(), s1.label.c_str(),
                      targets_[static_cast<size_t>(s2.target)].system->name().c_str(), s2.label.c_str(), c.depth,
                      c.force1.x(), c.force1.y(), c.force1.z());
        text += line;
      }
      world.log("contact", name(), text);
    }
  }

  void shutdown(World&) override {
    manager_.reset();
    shapes_.clear();
  }

 private:
  static std::vector<int> parents(const ModelDescription& m) {
    std::vector<int> out(m.bodies.size(), -1);
    for (size_t i = 0; i < m.joints.size(); ++i)
      if (!m.joints[i].parent.empty()) out[i] = m.bodyIndex(m.joints[i].parent);
    return out;
  }

  int targetIndex(const std::string& name) const {
    for (size_t i = 0; i < targets_.size(); ++i)
      if (targets_[i].system->name() == name) return static_cast<int>(i);
    return -1;
  }

  const BodyState& committed(const ShapeRef& s) const {
    return targets_[static_cast<size_t>(s.target)].system->bodies[static_cast<size_t>(s.body)];
  }

  void addShapes(int t) {
    const ModelDescription& m = *targets_[static_cast<size_t>(t)].system->model();
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      const BodyDescription& body = m.bodies[b];
      for (size_t k = 0; k < body.collision.size(); ++k) {
        const ShapeDescription& sd = body.collision[k];
        ShapeRef ref;
        ref.target = t;
        ref.body = static_cast<int>(b);
        ref.label = body.name + "." + shapeTypeName(sd.type) + std::to_string(k);
        ref.X_body_shape.linear() = sd.rotation.toRotationMatrix();
        ref.X_body_shape.translation() = sd.position;
        std::shared_ptr<fcl::CollisionGeometryd> geometry;
        switch (sd.type) {
          case ShapeType::Sphere:
            geometry = std::make_shared<fcl::Sphered>(sd.radius);
            break;
          case ShapeType::Capsule:
            // FCL's capsule lies along its local z; ours along y: turn z onto y.
            geometry = std::make_shared<fcl::Capsuled>(sd.radius, sd.length);
            ref.X_body_shape.linear() = ref.X_body_shape.linear() * Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitX()).toRotationMatrix();
            break;
          case ShapeType::Box:
            geometry = std::make_shared<fcl::Boxd>(sd.size.x(), sd.size.y(), sd.size.z());
            break;
          case ShapeType::Mesh:
            geometry = loadMeshGeometry(m, sd);
            break;
        }
        ref.object = std::make_unique<fcl::CollisionObjectd>(geometry);  // computes the local AABB
        ref.boundCentre = ref.X_body_shape * geometry->aabb_center;
        ref.boundRadius = geometry->aabb_radius;
        ref.object->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(shapes_.size())));
        shapes_.push_back(std::move(ref));
      }
    }
  }

  // Target t's reach (Target): from its root body's origin, the joints' offsets along the chain to
  // each body (a rotation moves no origin away from its joint), then the shape's bounding cube
  // (the cube of spheresMayTouch; √3 its half-side covers its corners), with a margin for rounding.
  void setReach(Target& t, int index) const {
    const ModelDescription& m = *t.system->model();
    int roots = 0;
    for (size_t b = 0; b < t.parent.size(); ++b)
      if (t.parent[b] < 0) ++roots, t.root = static_cast<int>(b);
    if (roots != 1) return;
    std::vector<double> chain(m.bodies.size(), 0.0);  // joint b moves body b
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      for (int k = static_cast<int>(b); t.parent[static_cast<size_t>(k)] >= 0; k = t.parent[static_cast<size_t>(k)]) {
        if (m.joints[static_cast<size_t>(k)].type == JointType::Prismatic) return;
        chain[b] += m.joints[static_cast<size_t>(k)].parentPosition.norm();
      }
    }
    double reach = 0.0;
    for (const ShapeRef& s : shapes_) {
      if (s.target != index) continue;
      const double half = s.boundRadius * (1.0 + 1e-9) + 1e-9;
      reach = std::max(reach, chain[static_cast<size_t>(s.body)] + s.boundCentre.norm() + std::sqrt(3.0) * half);
    }
    t.reach = reach * (1.0 + 1e-9) + 1e-6;
  }

  // Whether two shapes may collide (see the file comment).
  bool mayCollide(const ShapeRef& a, const ShapeRef& b) const {
    if (a.target != b.target)
      return allowed_[static_cast<size_t>(a.target) * targets_.size() + static_cast<size_t>(b.target)];
    if (!selfCollision_ || a.body == b.body) return false;
    const Target& t = targets_[static_cast<size_t>(a.target)];
    if (t.parent[static_cast<size_t>(a.body)] == b.body || t.parent[static_cast<size_t>(b.body)] == a.body) return false;
    return !t.skip.count({std::min(a.body, b.body), std::max(a.body, b.body)});
  }

  struct Query {
    Collision* self = nullptr;
    bool initial = false;  // collecting the overlaps of the starting state
  };

  static bool onPair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* q = static_cast<Query*>(data);
    Collision& c = *q->self;
    int i1 = static_cast<int>(reinterpret_cast<intptr_t>(o1->getUserData()));
    int i2 = static_cast<int>(reinterpret_cast<intptr_t>(o2->getUserData()));
    // The pair in shape order whatever the tree's order (see the file comment).
    if (i1 > i2) {
      std::swap(o1, o2);
      std::swap(i1, i2);
    }
    const ShapeRef& a = c.shapes_[static_cast<size_t>(i1)];
    const ShapeRef& b = c.shapes_[static_cast<size_t>(i2)];
    if (q->initial) {
      // Same system, not adjacent, already overlapping: never a collision.
      if (a.target == b.target && c.mayCollide(a, b)) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        if (fcl::collide(o1, o2, request, result) > 0)
          c.targets_[static_cast<size_t>(a.target)].skip.insert({std::min(a.body, b.body), std::max(a.body, b.body)});
      }
      return false;
    }
    if (!c.mayCollide(a, b)) return false;
    fcl::CollisionRequestd request(static_cast<size_t>(c.perPair_), true);
    fcl::CollisionResultd result;
    fcl::collide(o1, o2, request, result);
    for (size_t k = 0; k < result.numContacts(); ++k) {
      if (c.contacts_.size() >= c.maxContacts_) return true;  // full: stop the broad phase
      const fcl::Contactd& fc = result.getContact(k);
      // FCL's o1/o2 in the contact are geometries; match them to the objects' order.
      const bool swapped = fc.o1 != o1->collisionGeometry().get();
      StoredContact sc;
      sc.shape1 = swapped ? i2 : i1;
      sc.shape2 = swapped ? i1 : i2;
      sc.order = static_cast<int>(k);
      sc.normal = fc.normal.normalized();
      sc.depth = fc.penetration_depth;
      sc.point = fc.pos;
      const BodyState& b1 = c.committed(c.shapes_[static_cast<size_t>(sc.shape1)]);
      const BodyState& b2 = c.committed(c.shapes_[static_cast<size_t>(sc.shape2)]);
      sc.local1 = b1.R.transpose() * (fc.pos - b1.p);
      sc.local2 = b2.R.transpose() * (fc.pos - b2.p);
      c.contacts_.push_back(sc);
    }
    return false;
  }

  // A cheaper, conservative systemsMayTouch before any FCL object is moved: the same test on the
  // cubes around the shapes' bounding spheres, which contain the AABBs FCL would compute (with a
  // margin for round-off). False only if systemsMayTouch would be false.
  bool spheresMayTouch() {
    const size_t n = targets_.size();
    // First the reaches: systems farther apart than theirs (a parked ball) need no shape.
    bool near = false;
    for (size_t i = 0; i < n && !near; ++i)
      for (size_t j = i + 1; j < n && !near; ++j) {
        if (!(allowed_[i * n + j] || allowed_[j * n + i])) continue;
        const Target &a = targets_[i], &b = targets_[j];
        const Vec3 d = a.system->bodies[static_cast<size_t>(a.root)].p - b.system->bodies[static_cast<size_t>(b.root)].p;
        near = !(d.cwiseAbs().maxCoeff() > a.reach + b.reach);
      }
    if (!near) return false;
    const Vec3 inf = Vec3::Constant(std::numeric_limits<double>::infinity());
    std::fill(sphereLo_.begin(), sphereLo_.end(), inf);
    std::fill(sphereHi_.begin(), sphereHi_.end(), -inf);
    for (const ShapeRef& s : shapes_) {
      const BodyState& b = committed(s);
      const Vec3 c = b.toWorld(s.boundCentre);
      const Vec3 r = Vec3::Constant(s.boundRadius * (1.0 + 1e-9) + 1e-9);
      const size_t t = static_cast<size_t>(s.target);
      sphereLo_[t] = sphereLo_[t].cwiseMin(c - r);
      sphereHi_[t] = sphereHi_[t].cwiseMax(c + r);
    }
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        if ((allowed_[i * n + j] || allowed_[j * n + i]) && (sphereLo_[i].array() <= sphereHi_[j].array()).all() &&
            (sphereLo_[j].array() <= sphereHi_[i].array()).all())
          return true;
    return false;
  }

  // Whether the bounds of two systems that may collide overlap (shapes' AABBs already computed).
  bool systemsMayTouch() {
    const size_t n = targets_.size();
    for (fcl::AABBd& box : systemBounds_) box = fcl::AABBd();
    for (const ShapeRef& s : shapes_) systemBounds_[static_cast<size_t>(s.target)] += s.object->getAABB();
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        if ((allowed_[i * n + j] || allowed_[j * n + i]) && systemBounds_[i].overlap(systemBounds_[j])) return true;
    return false;
  }

  void detect() {
    contacts_.clear();
    Query q{this, false};
    manager_->collide(&q, &Collision::onPair);
    // Independent of the tree's traversal order; the keys are unique, so std::sort (which does
    // not allocate, unlike stable_sort) is deterministic.
    std::sort(contacts_.begin(), contacts_.end(), [](const StoredContact& a, const StoredContact& b) {
      const int a1 = std::min(a.shape1, a.shape2), b1 = std::min(b.shape1, b.shape2);
      if (a1 != b1) return a1 < b1;
      const int a2 = std::max(a.shape1, a.shape2), b2 = std::max(b.shape1, b.shape2);
      if (a2 != b2) return a2 < b2;
      return a.order < b.order;
    });
  }

  void excludeInitialOverlaps(World& world) {
    excludedInitial_ = true;
    if (!selfCollision_) return;
    Query q{this, true};
    manager_->collide(&q, &Collision::onPair);
    for (const Target& t : targets_) {
      if (t.skip.empty()) continue;
      std::string text = t.system->name() + ": " + std::to_string(t.skip.size()) +
                         " body pairs overlap at the start and never collide:";
      const ModelDescription& m = *t.system->model();
      for (const auto& [a, b] : t.skip)
        text += " " + m.bodies[static_cast<size_t>(a)].name + "/" + m.bodies[static_cast<size_t>(b)].name;
      world.log("info", name(), text);
    }
  }

  // The force on body 1 at its contact point, at the given states; false when not touching.
  bool contactForce(const StoredContact& c, const BodyState& b1, const BodyState& b2, Vec3& p1, Vec3& f1) const {
    p1 = b1.toWorld(c.local1);
    const Vec3 p2 = b2.toWorld(c.local2);
    const double depth = c.depth + (p1 - p2).dot(c.normal);
    if (depth <= 0.0) return false;
    const Vec3 vRel = b1.pointVelocity(p1) - b2.pointVelocity(p2);
    // normalForce takes the separating speed along the normal pointing to the body (here -n).
    const double vn = -vRel.dot(c.normal);
    const double fn = normalForce(settings_, depth, vn);
    const FrictionForce ft = frictionForce(settings_, Vec3::Zero(), tangential(vRel, c.normal), fn);
    f1 = -fn * c.normal + ft.force;
    return true;
  }

  PenaltyContactSettings settings_;
  bool selfCollision_ = true, logContacts_ = false, excludedInitial_ = false;
  int perPair_ = 4;
  size_t maxContacts_ = 512;
  std::vector<std::string> pairNames_;
  std::vector<Target> targets_;
  std::vector<bool> allowed_;
  std::vector<ShapeRef> shapes_;
  std::vector<fcl::AABBd> systemBounds_;  // per target, scratch of systemsMayTouch()
  std::vector<Vec3> sphereLo_, sphereHi_;  // per target, scratch of spheresMayTouch()
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
  std::vector<StoredContact> contacts_;
};

const ParamDecl kParams[] = {
    {"stiffness", STUNTMAN_PARAM_DOUBLE, "1e5", "N/m", 0.0, 1e9, "normal spring per contact point"},
    {"damping", STUNTMAN_PARAM_DOUBLE, "300", "N*s/m", 0.0, 1e7, "normal damper per contact point"},
    {"friction", STUNTMAN_PARAM_DOUBLE, "0.5", "", 0.0, 5.0, "Coulomb coefficient between bodies"},
    {"friction_damping", STUNTMAN_PARAM_DOUBLE, "300", "N*s/m", 0.0, 1e7, "tangential damper (no anchor spring)"},
    {"pairs", STUNTMAN_PARAM_STRING_LIST, "[]", "", 1, 0, "system pairs 'a:b' that collide (empty: all pairs)"},
    {"self_collision", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "bodies of one system collide (adjacent ones never)"},
    {"contacts_per_pair", STUNTMAN_PARAM_INT, "4", "", 1, 64, "contact points asked of FCL per shape pair"},
    {"max_contacts", STUNTMAN_PARAM_INT, "512", "", 1, 100000, "contact points kept per step"},
    {"log_contacts", STUNTMAN_PARAM_BOOL, "false", "", 1, 0, "log the collisions after every step"},
};

}  // namespace

}  // namespace stuntman::contact

STUNTMAN_PLUGIN("stuntman-collision", "1.0.0",
                STUNTMAN_TYPE(Actuator, "collision", stuntman::contact::Collision, stuntman::contact::kParams,
                              "penalty collisions between systems' shapes (FCL)"))
