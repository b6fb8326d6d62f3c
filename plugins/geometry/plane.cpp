// `plane`: the infinite half-space below a plane through `point` with unit normal `normal`.
//
// Signed distance d(p) = (p - point)·n, exact everywhere; the closest point is p - d n. Drawn as
// a square of side draw_size centred on `point`.
#include "geometry_types.hpp"

#include "stuntman/plugin.hpp"

#include <cmath>
#include <utility>

namespace stuntman::geometry {

namespace {

class Plane : public Geometry {
 public:
  void configure(const Params& p) override {
    const Vec3 n = p.getVec3("normal");
    if (n.norm() < 1e-9) throw SceneError(p.where("normal"), "the normal must not be zero; expected e.g. [0, 1, 0]");
    normal_ = n.normalized();
    point_ = p.getVec3("point");
    drawSize_ = p.getDouble("draw_size");
  }

  SurfaceSample sample(const Vec3& x) const override {
    SurfaceSample s;
    s.distance = (x - point_).dot(normal_);
    s.normal = normal_;
    s.point = x - s.distance * normal_;
    return s;
  }

  void triangulate(std::vector<Vec3>& vertices, std::vector<int>& indices) const override {
    // Two in-plane axes t1, t2 with t1 × t2 = n, so the quad faces along the normal.
    const Vec3 helper = std::abs(normal_.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitX();
    const Vec3 t1 = helper.cross(normal_).normalized();
    const Vec3 t2 = normal_.cross(t1);
    const double h = 0.5 * drawSize_;
    const int base = static_cast<int>(vertices.size());
    for (const auto& [a, b] : {std::pair{-h, -h}, std::pair{h, -h}, std::pair{h, h}, std::pair{-h, h}})
      vertices.push_back(point_ + a * t1 + b * t2);
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }

 private:
  Vec3 point_ = Vec3::Zero(), normal_ = Vec3::UnitY();
  double drawSize_ = 40.0;
};

const ParamDecl kParams[] = {
    {"point", STUNTMAN_PARAM_VEC3, "[0, 0, 0]", "m", 1, 0, "a point of the plane"},
    {"normal", STUNTMAN_PARAM_VEC3, "[0, 1, 0]", "", 1, 0, "outward normal (normalised on load)"},
    {"draw_size", STUNTMAN_PARAM_DOUBLE, "40", "m", 0.01, 1e4, "side of the square drawn for it"},
};

}  // namespace

StuntmanTypeInfo planeType() {
  return STUNTMAN_TYPE(Geometry, "plane", Plane, kParams, "an infinite plane (the ground)");
}

}  // namespace stuntman::geometry
