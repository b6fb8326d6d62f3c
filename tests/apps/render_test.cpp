// The renderer under OSMesa: a reference scene against a golden image, the real characters drawn,
// and the GL-free parts it rests on (hull, overlays, picking, camera, pose kinematics).
//
// Regenerate the golden image after an intended change of the renderer or of the reference scene:
//   STUNTMAN_UPDATE_GOLDEN=1 ctest -R apps_render_test     (then look at tests/apps/golden/*.png)
#include "stuntman/model_io.hpp"
#include "stuntman/render/offscreen_context.hpp"
#include "stuntman/render/overlays.hpp"
#include "stuntman/render/picking.hpp"
#include "stuntman/render/pose_system.hpp"
#include "stuntman/render/renderer.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace stuntman;
using namespace stuntman::render;

namespace {

const std::string kSource = STUNTMAN_SOURCE_DIR;
const std::string kOut = std::string(STUNTMAN_BINARY_DIR) + "/tests/apps/output";

// Thresholds of the golden comparison: llvmpipe is deterministic on one machine; these leave room
// for another Mesa version's rounding while catching a moved limb or a lost overlay.
constexpr double kMaxMeanAbsolute = 1.5;   // of 255, over all channels
constexpr double kMaxFractionOver = 0.004; // pixels with a channel off by more than 24

struct Gl {
  OffscreenContext context{640, 400};
  Renderer renderer{OffscreenContext::getProcAddress()};
};
Gl& gl() {
  static Gl instance;
  instance.context.makeCurrent();
  return instance;
}

PoseSystem& poseOf(World& w) { return dynamic_cast<PoseSystem&>(*w.systems().front()); }

void setDof(PoseSystem& s, const std::string& dof, double value) {
  const int i = s.coordinateIndex(dof);
  REQUIRE(i >= 0);
  s.q[i] = value;
}

// The reference scene: the test character mid-step with its head at a joint limit, the standing
// foot's four contacts carrying its weight, and every overlay on.
std::unique_ptr<World> referenceWorld(double kneeBend = 0.9) {
  auto w = makePoseWorld(kSource + "/tests/apps/data/reference_character.yaml", "ref");
  PoseSystem& s = poseOf(*w);
  setDof(s, "hip_r.flex", -0.5);
  setDof(s, "knee_r.flex", kneeBend);
  setDof(s, "shoulder.flex", -0.7);
  setDof(s, "waist.flex", 0.15);
  setDof(s, "neck.flex", -1.0);  // at its lower limit
  s.refresh();
  const ModelDescription& m = *s.model();
  const int foot = m.bodyIndex("foot_l");
  for (const auto& c : m.bodies[size_t(foot)].contactPoints) {
    ContactRecord r;
    r.system = &s;
    r.body = foot;
    r.point = s.bodies[size_t(foot)].toWorld(c.position);
    r.force = Vec3(25, 170, 0);
    w->contacts().push_back(r);
  }
  return w;
}

Image renderReference(const World& w, int width = 640, int height = 400) {
  Camera cam;
  cam.target = Vec3(0.05, 0.8, 0);
  cam.distance = 3.2;
  cam.yaw = 0.5;
  cam.pitch = 0.22;
  gl().renderer.render(w, cam, width, height);
  return gl().renderer.readPixels(width, height);
}

}  // namespace

TEST_CASE("the reference scene matches its golden image", "[apps][render][golden]") {
  auto w = referenceWorld();
  const Image img = renderReference(*w);
  const std::string golden = kSource + "/tests/apps/golden/reference.png";
  std::filesystem::create_directories(kOut);
  const char* update = std::getenv("STUNTMAN_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    writePng(golden, img);
    WARN("golden image rewritten: " << golden);
    return;
  }
  REQUIRE(std::filesystem::exists(golden));
  const Image expected = readPng(golden);
  const ImageDifference d = compareImages(img, expected);
  INFO("renderer: " << gl().renderer.glVersion());
  INFO("mean |difference| " << d.meanAbsolute << " (max " << kMaxMeanAbsolute << "), fraction of pixels off by > 24: "
                            << d.fractionOver << " (max " << kMaxFractionOver << ")");
  const bool ok = d.meanAbsolute <= kMaxMeanAbsolute && d.fractionOver <= kMaxFractionOver;
  if (!ok) {
    writePng(kOut + "/reference_rendered.png", img);
    writePng(kOut + "/reference_diff.png", differenceImage(img, expected));
    WARN("wrote " << kOut << "/reference_rendered.png and reference_diff.png");
  }
  CHECK(ok);
}

TEST_CASE("the golden comparison notices a moved limb", "[apps][render][golden]") {
  // The same scene with the swinging knee bent 0.25 rad more must fail the thresholds.
  auto a = referenceWorld(0.9), b = referenceWorld(1.15);
  const ImageDifference d = compareImages(renderReference(*a), renderReference(*b));
  CHECK((d.meanAbsolute > kMaxMeanAbsolute || d.fractionOver > kMaxFractionOver));
}

TEST_CASE("overlays change the picture where they should", "[apps][render]") {
  auto w = referenceWorld();
  Camera cam = defaultCamera(*w);
  RenderOptions none;
  none.supportPolygon = none.centerOfMass = none.contactForces = none.pelvisAxes = none.jointLimits = false;
  gl().renderer.render(*w, cam, 320, 200, none);
  const Image bare = gl().renderer.readPixels(320, 200);
  gl().renderer.render(*w, cam, 320, 200);
  const Image full = gl().renderer.readPixels(320, 200);
  CHECK(compareImages(bare, full).fractionOver > 0.001);
  // Shadows darken the ground beside the character.
  RenderOptions noShadow = none;
  noShadow.shadows = false;
  gl().renderer.render(*w, cam, 320, 200, noShadow);
  CHECK(compareImages(bare, gl().renderer.readPixels(320, 200)).fractionOver > 0.002);
}

TEST_CASE("the two characters render with their glTF meshes", "[apps][render]") {
  for (const char* model : {"robot", "skeleton"}) {
    auto w = makePoseWorld(kSource + "/assets/models/" + model + ".yaml", model);
    const Camera cam = defaultCamera(*w);
    RenderOptions o;
    gl().renderer.render(*w, cam, 320, 240, o);
    const Image img = gl().renderer.readPixels(320, 240);
    // The character's pixels: where the picture differs from the same view of an empty world.
    World empty;
    empty.init();
    gl().renderer.render(empty, cam, 320, 240, o);
    const Image ground = gl().renderer.readPixels(320, 240);
    const double character = compareImages(img, ground).fractionOver;
    INFO(model << ": " << character << " of the pixels show the character or its shadow");
    CHECK(character > 0.03);
    CHECK(gl().renderer.meshes().file(kSource + "/assets/meshes/human/head.glb").indices.size() > 30);
  }
}

TEST_CASE("pose kinematics at zero match the model's standing pose", "[apps][render]") {
  for (const char* model : {"robot", "skeleton"}) {
    const ModelDescription m = loadModelFile(kSource + "/assets/models/" + model + ".yaml");
    PoseSystem s(m);
    const StandingPose pose = computeStandingPose(m);
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      CHECK((s.bodies[b].p - pose.X_world_body[b].translation()).norm() < 1e-12);
      CHECK((s.bodies[b].R - pose.X_world_body[b].linear()).norm() < 1e-12);
    }
  }
}

TEST_CASE("overlay quantities", "[apps][render]") {
  SECTION("convex hull drops interior and collinear points") {
    const std::vector<Vec3> hull = convexHullXZ({{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {0.5, 0, 0.5}, {0.5, 0, 0}});
    CHECK(hull.size() == 4);
    // The shoelace area in (x, z) is 1 either way round.
    double area = 0;
    for (size_t i = 0; i < hull.size(); ++i) {
      const Vec3 &a = hull[i], &b = hull[(i + 1) % hull.size()];
      area += a.x() * b.z() - b.x() * a.z();
    }
    CHECK(std::abs(area) == Approx(2.0));
    CHECK(convexHullXZ({{1, 0, 1}, {1, 0, 1}}).size() == 1);
  }
  SECTION("COM, support polygon and joints at limits of the reference scene") {
    auto w = referenceWorld();
    const SceneOverlay ov = computeOverlay(*w);
    REQUIRE(ov.characters.size() == 1);
    const CharacterOverlay& ch = ov.characters[0];
    CHECK(ch.mass == Approx(69.6));
    CHECK(ch.comGround.y() == Approx(0.0));
    CHECK(ch.supportPolygon.size() == 4);
    CHECK(ov.totalContactForce == Approx(4 * Vec3(25, 170, 0).norm()));
    REQUIRE(ov.jointsAtLimits.size() == 1);
    CHECK(w->systems()[0]->model()->joints[size_t(ov.jointsAtLimits[0].joint)].name == "neck");
    CHECK_FALSE(ov.jointsAtLimits[0].upper);
    // Standing pose: the COM of the overlay is the model's.
    auto standing = makePoseWorld(kSource + "/tests/apps/data/reference_character.yaml");
    const StandingPose pose = computeStandingPose(*standing->systems()[0]->model());
    CHECK((computeOverlay(*standing).characters[0].com - pose.com).norm() < 1e-12);
  }
}

TEST_CASE("picking finds the body under a ray", "[apps][render]") {
  auto w = makePoseWorld(kSource + "/tests/apps/data/reference_character.yaml");
  MeshCache meshes;
  const System& s = *w->systems()[0];
  const int head = s.model()->bodyIndex("head");
  const Vec3 headCentre = s.bodies[size_t(head)].toWorld(Vec3(0.01, 0.187, 0));
  // From the front, level with the head's sphere.
  auto hit = pickBody(*w, Ray{headCentre + Vec3(3, 0, 0), -Vec3::UnitX()}, meshes);
  REQUIRE(hit);
  CHECK(hit->body == head);
  CHECK(hit->distance == Approx(3 - 0.11).margin(1e-9));
  // Through the camera: the centre pixel looks at the camera target.
  Camera cam;
  cam.target = headCentre;
  const Ray r = cam.rayThrough(99.5, 49.5, 200, 100);
  CHECK((r.direction - (cam.target - cam.eye()).normalized()).norm() < 1e-9);
  hit = pickBody(*w, r, meshes);
  REQUIRE(hit);
  CHECK(hit->body == head);
  CHECK_FALSE(pickBody(*w, Ray{Vec3(0, 5, 5), Vec3::UnitZ()}, meshes));
}
