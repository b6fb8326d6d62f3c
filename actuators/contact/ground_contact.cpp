// `ground_contact`: penalty contact between the contact sources of its systems (contact points,
// shape spheres and corners; contact_sources.hpp) and the scene's geometries.
//
// One slot per (source, geometry) pair holds the contact's state between steps: whether it is
// active, its anchor A on the surface and the body-frame material point it tracks.
//
//   exert (every integrator stage, stage state, no allocation):
//     centre c = X_body(stage)·local; sample the geometry at c -> distance, normal n
//     d = radius - distance (> 0: penetrating); witness w = c - radius n; v = velocity of w
//     F_n = normalForce(d, v·n); δ = tangential(X_body(stage)·m - A) for an active slot, else 0
//     F = F_n n + frictionForce(δ, v_t, F_n); added to the body's wrench at w
//   afterStep (committed state):
//     touchdown: A = closest surface point of w, m = w in the body frame
//     continuing: δ = tangential(X_body·m - A); the material point is re-seated on the new
//       witness (a rolling sphere touches with another point) and A moved to keep δ; then the
//       stick-slip rule (slideElongation) moves A along the slip when the cone is exceeded
//     lift-off (d <= 0): the slot is released
//     the active contacts are published to world.contacts(), and logged if log_contacts is set.
// The anchors only change on the committed state, so the four RK4 stages of a step see one
// consistent spring; the forces follow the stage state through c, w and v.
//
// Stage-one reuse: the first stage of the next step is at the committed state afterStep has just
// sampled, so afterStep also keeps, per touching pair, the force that stage would compute (the
// same sample, witness, velocity and normal force; the friction of the anchor it has just set),
// and exert adds those, in its own order, instead of sampling again — bitwise the same forces, a
// quarter of the sampling saved. Only while the system's (q, v) are bitwise those afterStep saw:
// a state written between steps (a script, a throw, a drag) is sampled afresh.
//
// Clearance culling: a signed distance is 1-Lipschitz (|d(x) - d(y)| <= |x - y|; the geometries
// give exact distances, signed_distance.hpp), and so is the distance to a geometry's bounds, a
// lower bound of its distance. A source whose sphere was found clear of every surface by e at
// centre c0 cannot touch any while its centre stays within e - kClearanceMargin of c0, so it is
// skipped without sampling until it leaves that ball. The margin covers the rounding of the
// distances (~1e-15 m here); skipped pairs are exactly those that would have found depth <= 0,
// so the forces and slots are bitwise those of sampling every pair. The same bound is kept at two
// more levels: per body (a run of a body's sources, all within `reach` of its origin: the origin's
// clearance less the reach clears them all, one test instead of one per source) and per (source,
// surface) pair (a foot standing on the platform does not sample the floor every stage).
#include "contact_sources.hpp"
#include "penalty_contact.hpp"

#include "stuntman/plugin.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stuntman::contact {

namespace {

// Where a source (or a body origin) was last found clear of every surface, or of one surface for a
// pair, and by how much (see clearance culling).
struct Clearance {
  Vec3 centre = Vec3::Zero();  // world, m
  double slack = -1.0;         // m; the source is skipped while |c - centre| < slack (none if <= 0)
};

struct Slot {
  // Where this source was last found clear of this surface by sampling it (pair culling: a foot
  // on one surface need not sample the others every stage).
  Clearance clearance;
  bool active = false;
  bool sliding = false;
  Vec3 anchor = Vec3::Zero();        // world, on the surface
  Vec3 material = Vec3::Zero();      // body frame: the body's point the anchor spring holds
  Vec3 point = Vec3::Zero();         // committed witness, world (for the records)
  Vec3 normal = Vec3::UnitY();
  Vec3 force = Vec3::Zero();         // committed total force on the body, N
  Vec3 firstForce = Vec3::Zero();    // the force at the next step's first stage (stage-one reuse)
};

// A run of consecutive sources on one body (body culling): every source sphere lies within
// `reach` of the body origin, so all of them are clear while the origin stays within
// clearance.slack of clearance.centre.
struct BodyRun {
  int body = -1;
  size_t first = 0, last = 0;  // sources [first, last)
  double reach = 0.0;          // m, max |local| + radius over the run
  Clearance clearance;         // of the body origin
  // After a failed body test the next is skipped this many times (doubling while they fail: a
  // foot on the ground would otherwise pay for one every stage).
  int wait = 0, backoff = 0;
  // Whether a slot of the run may be active (set by afterStep): the slots of a run that stays
  // clear are released once, not at every step.
  bool touching = false;
};

struct Target {
  System* system = nullptr;
  std::vector<ContactSource> sources;
  std::vector<Slot> slots;  // slots[source * geometries + g]
  std::vector<Clearance> clearance;  // per source
  std::vector<BodyRun> runs;         // the sources in order, cut where the body changes
  // Stage-one reuse: the touching slots after afterStep, in exert's order, with their bodies,
  // valid while the system's state is still (q, v).
  std::vector<std::pair<size_t, int>> firstStageSlots;
  Eigen::VectorXd q, v;
  bool firstStageValid = false;
};

// Far above the rounding of any distance in a scene of some hundred metres, far below a contact.
constexpr double kClearanceMargin = 1e-6;  // m

struct Surface {
  const Geometry* geometry = nullptr;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // bounds, for a cheap rejection
};

// Squared distance from p to an axis-aligned box (0 inside); its root is a lower bound of the
// distance to a solid in the box.
double boundsDistance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).squaredNorm();
}

// Whether a source of this radius is clear of the bounds; for a contact point without the root.
bool outsideBounds(double distance2, double radius) {
  return radius == 0.0 ? distance2 > 0.0 : std::sqrt(distance2) > radius;
}

// body.pointVelocity(x), written on scalars: Eigen stores the cross product as scalars and reads
// it back as one 16-byte load, which stalls store forwarding on this hot path. Same operations,
// same order, so bitwise the same result.
Vec3 pointVelocity(const BodyState& body, const Vec3& x) {
  const double rx = x.x() - body.p.x(), ry = x.y() - body.p.y(), rz = x.z() - body.p.z();
  const Vec3& w = body.omega;
  return Vec3(body.v.x() + (w.y() * rz - w.z() * ry), body.v.y() + (w.z() * rx - w.x() * rz),
              body.v.z() + (w.x() * ry - w.y() * rx));
}

// The tangential elongation of a slot's anchor spring at the body's pose (none for a new touch).
Vec3 slotElongation(const Slot& slot, const BodyState& body, const Vec3& normal) {
  return slot.active ? tangential(body.toWorld(slot.material) - slot.anchor, normal) : Vec3::Zero();
}

// The force of a touching pair on the body: F_n n, then friction from the anchor spring.
Vec3 pairForce(const PenaltyContactSettings& k, const Vec3& elongation, const Vec3& tangentVelocity, double fn,
               const Vec3& normal) {
  return fn * normal + frictionForce(k, elongation, tangentVelocity, fn).force;
}

// Whether the source centred at c is still inside the ball its last clearance guarantees.
bool provenClear(const Clearance& k, const Vec3& c) {
  return k.slack > 0.0 && (c - k.centre).squaredNorm() < k.slack * k.slack;
}

// Whether a source centred at c is proven clear of one surface by its pair clearance k; then the
// source's gap takes the lower bound of its clearance that k still guarantees (its root only
// while the gap is positive: a touching source keeps no clearance).
bool pairClear(const Clearance& k, const Vec3& c, double& gap) {
  if (!(k.slack > 0.0)) return false;
  const double moved2 = (c - k.centre).squaredNorm();
  if (!(moved2 < k.slack * k.slack)) return false;
  if (gap > 0.0) gap = std::min(gap, k.slack - std::sqrt(moved2));
  return true;
}

// Whether the source `src` centred at c touches surface `surf`, through the culling (the pair's
// clearance, then the surface's bounds; header comment): if so, its sample and depth > 0. A pair
// sampled clear keeps a clearance; `gap` takes the source's lower bound in every case.
// Inlined: it runs for every (source, surface) pair at every stage, and out of line its call and
// the copy of the sample through memory cost as much as the culling itself.
[[gnu::always_inline]] inline bool touches(Slot& slot, const Surface& surf, const ContactSource& src, const Vec3& c,
                                           double& gap, SurfaceSample& s, double& depth) {
  if (pairClear(slot.clearance, c, gap)) return false;
  const double toBounds2 = boundsDistance2(c, surf.lo, surf.hi);
  if (outsideBounds(toBounds2, src.radius)) {
    // Once a surface is touched (gap < 0) no clearance is kept, so the root can wait.
    if (gap > 0.0) gap = std::min(gap, std::sqrt(toBounds2) - src.radius);
    return false;
  }
  s = surf.geometry->sample(c);
  depth = src.radius - s.distance;
  gap = std::min(gap, -depth);
  if (depth > 0.0) return true;
  slot.clearance = Clearance{c, -depth - kClearanceMargin};
  return false;
}

// The sources of a target as runs on one body each, in source order (so that the loads on a body
// are summed in the order of its sources, and contacts published in source order).
std::vector<BodyRun> bodyRuns(const std::vector<ContactSource>& sources) {
  std::vector<BodyRun> runs;
  for (size_t i = 0; i < sources.size(); ++i) {
    const ContactSource& src = sources[i];
    if (runs.empty() || runs.back().body != src.body)
      runs.push_back(BodyRun{src.body, i, i, 0.0, Clearance{}, 0, 0, false});
    BodyRun& run = runs.back();
    run.last = i + 1;
    run.reach = std::max(run.reach, src.local.norm() + src.radius);
  }
  return runs;
}

class GroundContact : public Actuator {
 public:
  void configure(const Params& p) override {
    settings_.normalStiffness = p.getDouble("stiffness");
    settings_.normalDamping = p.getDouble("damping");
    settings_.tangentStiffness = p.getDouble("friction_stiffness");
    settings_.tangentDamping = p.getDouble("friction_damping");
    settings_.friction = p.getDouble("friction");
    logContacts_ = p.getBool("log_contacts");
    logEvery_ = static_cast<uint64_t>(p.getInt("log_every"));
    usePoints_ = p.getBool("points");
    const std::string shapes = p.getString("shapes");
    if (shapes == "none") shapeUse_ = ShapeUse::None;
    else if (shapes == "auto") shapeUse_ = ShapeUse::Auto;
    else if (shapes == "all") shapeUse_ = ShapeUse::All;
    else throw SceneError(p.where("shapes"), "expected none, auto or all, found '" + shapes + "'");
    geometryNames_ = p.getStrings("geometries");
  }

  void init(World& world) override {
    // The surfaces: the named geometries, or all of them.
    surfaces_.clear();
    if (geometryNames_.empty()) {
      for (const auto& g : world.geometries()) surfaces_.push_back({g.get()});
    } else {
      for (const std::string& n : geometryNames_) {
        const Geometry* g = world.findAs<Geometry>(n);
        if (!g) throw SceneError(params().where("geometries"), "no geometry named '" + n + "'");
        surfaces_.push_back({g});
      }
    }
    for (Surface& s : surfaces_) s.geometry->bounds(s.lo, s.hi);
    // The bodies: this actuator's systems, or every system with a model.
    targets_.clear();
    std::vector<System*> list = systems;
    if (list.empty())
      for (const auto& s : world.systems()) list.push_back(s.get());
    for (System* s : list) {
      if (!s->model()) continue;
      Target t;
      t.system = s;
      t.sources = contactSources(*s->model(), usePoints_, shapeUse_);
      t.slots.assign(t.sources.size() * surfaces_.size(), Slot{});
      t.clearance.assign(t.sources.size(), Clearance{});
      t.runs = bodyRuns(t.sources);
      t.firstStageSlots.reserve(t.slots.size());
      targets_.push_back(std::move(t));
    }
    world.contacts().reserve(world.contacts().size() + 64);
  }

  void exert(World&, Stage& stage) override {
    // Held in locals: the stores to the slots and wrenches below would otherwise make the
    // compiler reload (and divide out) surfaces_.size() for every pair.
    const size_t ns = surfaces_.size();
    const Surface* const surfaces = surfaces_.data();
    for (Target& t : targets_) {
      SystemStage* st = stage.find(t.system);
      if (!st) continue;
      if (stage.firstStage && t.firstStageValid && sameBits(*st->q, t.q) && sameBits(*st->v, t.v)) {
        // The committed state afterStep has just sampled: its touching pairs and their forces.
        for (const auto& [k, body] : t.firstStageSlots)
          st->wrenches[static_cast<size_t>(body)].addForceAt(t.slots[k].point, t.slots[k].firstForce);
        continue;
      }
      for (BodyRun& run : t.runs) {
        const BodyState& body = st->bodies[static_cast<size_t>(run.body)];
        if (bodyClear(run, body.p)) continue;
        for (size_t i = run.first; i < run.last; ++i) {
          const ContactSource& src = t.sources[i];
          const Vec3 centre = body.toWorld(src.local);
          Clearance& clear = t.clearance[i];
          if (provenClear(clear, centre)) continue;
          double gap = std::numeric_limits<double>::infinity();
          Slot* const slots = t.slots.data() + i * ns;
          for (size_t g = 0; g < ns; ++g) {
            Slot& slot = slots[g];
            SurfaceSample s;
            double depth = 0.0;
            if (!touches(slot, surfaces[g], src, centre, gap, s, depth)) continue;
            // The normal spring-damper at the witness, then friction from the anchor spring.
            const Vec3 witness = centre - src.radius * s.normal;
            const Vec3 v = pointVelocity(body, witness);
            const double vn = v.dot(s.normal);
            const double fn = normalForce(settings_, depth, vn);
            st->wrenches[static_cast<size_t>(src.body)].addForceAt(
                witness, pairForce(settings_, slotElongation(slot, body, s.normal), v - vn * s.normal, fn, s.normal));
          }
          clear = Clearance{centre, gap - kClearanceMargin};
        }
      }
    }
  }

  void afterStep(World& world) override {
    const size_t ns = surfaces_.size();
    const Surface* const surfaces = surfaces_.data();
    for (Target& t : targets_) {
      const System& sys = *t.system;
      if (sys.bodies.empty()) continue;
      Slot* const slots = t.slots.data();
      // (Asleep, the state and the slots stand, and so does the stage-one list.)
      if (!sys.asleep) {
        t.firstStageSlots.clear();
        t.q = sys.q;
        t.v = sys.v;
        t.firstStageValid = true;
      }
      if (sys.asleep) {
        // Nothing moved (System::asleep): the slots stand; their contacts are published again.
        for (size_t k = 0; k < t.slots.size(); ++k) {
          const Slot& slot = t.slots[k];
          if (!slot.active) continue;
          const ContactSource& src = t.sources[k / surfaces_.size()];
          world.contacts().push_back(ContactRecord{t.system, src.body, src.label.c_str(), slot.point, slot.normal,
                                                   slot.force, slot.sliding, this, surfaces_[k % surfaces_.size()].geometry});
        }
        continue;
      }
      for (BodyRun& run : t.runs) {
        const BodyState& body = sys.bodies[static_cast<size_t>(run.body)];
        const bool wasTouching = run.touching;
        if (bodyClear(run, body.p)) {
          if (wasTouching)
            for (size_t k = run.first * ns; k < run.last * ns; ++k) slots[k].active = false;
          run.touching = false;
          continue;
        }
        bool touching = false;
        for (size_t i = run.first; i < run.last; ++i) {
          const ContactSource& src = t.sources[i];
          const Vec3 centre = body.toWorld(src.local);
          Clearance& clear = t.clearance[i];
          if (provenClear(clear, centre)) {
            if (wasTouching)
              for (size_t g = 0; g < ns; ++g) slots[i * ns + g].active = false;
            continue;
          }
          double gap = std::numeric_limits<double>::infinity();
          for (size_t g = 0; g < ns; ++g) {
            Slot& slot = slots[i * ns + g];
            const Surface& surf = surfaces[g];
            SurfaceSample s;
            double depth = 0.0;
            if (!touches(slot, surf, src, centre, gap, s, depth)) {
              slot.active = false;
              continue;
            }
            const Vec3 witness = centre - src.radius * s.normal;
            const Vec3 surfacePoint = witness + depth * s.normal;
            const Vec3 local = body.R.transpose() * (witness - body.p);
            // Elongation carried over from the last step (zero at touchdown), kept while the
            // material point is re-seated on the new witness.
            Vec3 elongation = slotElongation(slot, body, s.normal);
            const Vec3 v = pointVelocity(body, witness);
            const double vn = v.dot(s.normal);
            const Vec3 vt = v - vn * s.normal;
            const double fn = normalForce(settings_, depth, vn);
            slot.force = pairForce(settings_, elongation, vt, fn, s.normal);
            bool sliding = false;
            elongation = slideElongation(settings_, elongation, vt, fn, sliding);
            slot.active = true;
            touching = true;
            slot.sliding = sliding;
            slot.material = local;
            slot.anchor = surfacePoint - elongation;
            slot.point = witness;
            slot.normal = s.normal;
            // What exert would find at the next step's first stage, at this same state: the same
            // sample, witness, velocity and normal force, and the friction of the anchor just set.
            slot.firstForce = pairForce(settings_, slotElongation(slot, body, s.normal), vt, fn, s.normal);
            t.firstStageSlots.emplace_back(static_cast<size_t>(&slot - slots), src.body);
            world.contacts().push_back(ContactRecord{t.system, src.body, src.label.c_str(), witness, s.normal,
                                                     slot.force, slot.sliding, this, surf.geometry});
          }
          clear = Clearance{centre, gap - kClearanceMargin};
        }
        run.touching = touching;
      }
    }
    if (logContacts_ && world.stepCount() % logEvery_ == 0) logContacts(world);
  }

 private:
  // Whether every source of the run is clear of every surface with the body origin at p: proven
  // by the run's last clearance, or else by the origin's distance to each surface (to its bounds
  // when outside them by more than needed, else its signed distance; both 1-Lipschitz lower
  // bounds of the distance to the solid): a source sphere, within reach of the origin, is then
  // clear by at least that distance - reach. When it is not, the run's sources are looked at one
  // by one; either way the skipped pairs are exactly pairs that would have found depth <= 0 (see
  // clearance culling), so the forces are bitwise the same.
  bool bodyClear(BodyRun& run, const Vec3& p) const {
    if (provenClear(run.clearance, p)) return true;
    if (run.wait > 0) {
      --run.wait;
      return false;
    }
    const double needed = run.reach + kClearanceMargin;
    double distance = std::numeric_limits<double>::infinity();
    for (const Surface& surf : surfaces_) {
      const double toBounds2 = boundsDistance2(p, surf.lo, surf.hi);
      // Within the bounds (or an unbounded plane): the signed distance itself.
      distance = std::min(distance,
                          toBounds2 > needed * needed ? std::sqrt(toBounds2) : surf.geometry->sample(p).distance);
      if (!(distance > needed)) {
        run.clearance.slack = -1.0;
        run.backoff = std::min(2 * run.backoff + 1, 63);
        run.wait = run.backoff;
        return false;
      }
    }
    run.clearance = Clearance{p, distance - needed};
    run.backoff = 0;
    return true;
  }

  // One log line per step listing this actuator's contacts (a debugging aid: it allocates).
  void logContacts(World& world) const {
    std::string text;
    int count = 0;
    char line[256];
    for (const ContactRecord& c : world.contacts()) {
      if (c.source != this) continue;
      ++count;
      std::snprintf(line, sizeof line, "\n  %s.%s on %s at (%.4f, %.4f, %.4f) F = (%.2f, %.2f, %.2f) N%s",
                    c.system->name().c_str(), c.label, c.other->name().c_str(), c.point.x(), c.point.y(), c.point.z(),
                    c.force.x(), c.force.y(), c.force.z(), c.sliding ? " sliding" : "");
      text += line;
    }
    world.log("contact", name(), std::to_string(count) + " contacts" + text);
  }

  PenaltyContactSettings settings_;
  bool logContacts_ = false, usePoints_ = true;
  uint64_t logEvery_ = 1;
  ShapeUse shapeUse_ = ShapeUse::Auto;
  std::vector<std::string> geometryNames_;
  std::vector<Surface> surfaces_;
  std::vector<Target> targets_;
};

const ParamDecl kParams[] = {
    {"stiffness", STUNTMAN_PARAM_DOUBLE, "1e5", "N/m", 0.0, 1e9, "normal spring k_n per contact"},
    {"damping", STUNTMAN_PARAM_DOUBLE, "300", "N*s/m", 0.0, 1e7, "normal damper c_n per contact"},
    {"friction_stiffness", STUNTMAN_PARAM_DOUBLE, "1e5", "N/m", 0.0, 1e9, "tangential anchor spring k_t"},
    {"friction_damping", STUNTMAN_PARAM_DOUBLE, "300", "N*s/m", 0.0, 1e7, "tangential damper c_t"},
    {"friction", STUNTMAN_PARAM_DOUBLE, "0.6", "", 0.0, 5.0, "Coulomb coefficient mu"},
    {"points", STUNTMAN_PARAM_BOOL, "true", "", 1, 0, "use the model's contact points"},
    {"shapes", STUNTMAN_PARAM_STRING, "auto", "", 1, 0,
     "collision shapes as contacts: none, auto (bodies without contact points), all"},
    {"geometries", STUNTMAN_PARAM_STRING_LIST, "[]", "", 1, 0, "geometries touched (empty: all)"},
    {"log_contacts", STUNTMAN_PARAM_BOOL, "false", "", 1, 0, "log the contacts after every step"},
    {"log_every", STUNTMAN_PARAM_INT, "1", "steps", 1, 1000000, "with log_contacts: log every N steps"},
};

}  // namespace

}  // namespace stuntman::contact

STUNTMAN_PLUGIN("stuntman-contact", "1.0.0",
                STUNTMAN_TYPE(Actuator, "ground_contact", stuntman::contact::GroundContact,
                              stuntman::contact::kParams, "penalty contact with the scene's geometries"))
