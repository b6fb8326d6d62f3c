// `slope`: ground inclined by `angle` rising along `direction` — an infinite inclined plane, or,
// with length > 0, a finite ramp (a wedge) of that horizontal length and `width`.
//
// Inclined plane: through `point` with unit normal n = cos(angle)·y - sin(angle)·u, u the
// horizontal uphill direction; d(p) = (p - point)·n, exact.
// Ramp: the right-triangle cross-section (0,0) (L,0) (L, L·tan(angle)) in (a along u, b up) from
// `point` (the toe of the ramp), extruded over |c| <= width/2; exact prism distance.
#include "geometry_types.hpp"
#include "signed_distance.hpp"

#include "stuntman/plugin.hpp"

#include <cmath>

namespace stuntman::geometry {

namespace {

class Slope : public Geometry {
 public:
  void configure(const Params& p) override {
    angle_ = p.getDouble("angle");
    length_ = p.getDouble("length");
    if (length_ > 0.0 && angle_ <= 0.0)
      throw SceneError(p.where("angle"), "a finite ramp (length > 0) needs a positive angle; turn it with 'direction'");
    halfWidth_ = 0.5 * p.getDouble("width");
    frame_ = PrismFrame::horizontal(p.getVec3("point"), p.getVec3("direction"));
    normal_ = std::cos(angle_) * frame_.up - std::sin(angle_) * frame_.u;
    wedge_ = {Vec2(0.0, 0.0), Vec2(length_, 0.0), Vec2(length_, length_ * std::tan(angle_))};
    drawSize_ = p.getDouble("draw_size");
  }

  SurfaceSample sample(const Vec3& x) const override {
    if (length_ > 0.0) return prismSample(frame_, wedge_, halfWidth_, x);
    SurfaceSample s;
    s.distance = (x - frame_.origin).dot(normal_);
    s.normal = normal_;
    s.point = x - s.distance * normal_;
    return s;
  }

  void triangulate(std::vector<Vec3>& vertices, std::vector<int>& indices) const override {
    if (length_ > 0.0) {
      appendConvexPrism(frame_, wedge_, halfWidth_, vertices, indices);
      return;
    }
    // A square of the inclined plane: along the slope line and across it.
    const Vec3 along = std::cos(angle_) * frame_.u + std::sin(angle_) * frame_.up;
    const double h = 0.5 * drawSize_;
    const int base = static_cast<int>(vertices.size());
    for (const auto& [a, c] : {std::pair{-h, h}, std::pair{h, h}, std::pair{h, -h}, std::pair{-h, -h}})
      vertices.push_back(frame_.origin + a * along + c * frame_.w);
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }

  void bounds(Vec3& lo, Vec3& hi) const override {
    if (length_ > 0.0) return prismBounds(frame_, wedge_, halfWidth_, lo, hi);
    Geometry::bounds(lo, hi);
  }

 private:
  PrismFrame frame_;
  Vec3 normal_ = Vec3::UnitY();
  double angle_ = 0.0, length_ = 0.0, halfWidth_ = 1.0, drawSize_ = 40.0;
  std::vector<Vec2> wedge_;
};

const ParamDecl kParams[] = {
    {"point", STUNTMAN_PARAM_VEC3, "[0, 0, 0]", "m", 1, 0, "a point of the inclined surface (a ramp's toe)"},
    {"direction", STUNTMAN_PARAM_VEC3, "[1, 0, 0]", "", 1, 0, "horizontal uphill direction"},
    {"angle", STUNTMAN_PARAM_DOUBLE, "0.2", "rad", -1.5, 1.5, "inclination from the horizontal"},
    {"length", STUNTMAN_PARAM_DOUBLE, "0", "m", 0, 1e4, "horizontal length of a finite ramp; 0 = infinite plane"},
    {"width", STUNTMAN_PARAM_DOUBLE, "2", "m", 0.001, 1e4, "width of a finite ramp"},
    {"draw_size", STUNTMAN_PARAM_DOUBLE, "40", "m", 0.01, 1e4, "side of the square drawn for an infinite slope"},
};

}  // namespace

StuntmanTypeInfo slopeType() {
  return STUNTMAN_TYPE(Geometry, "slope", Slope, kParams, "an inclined plane or a finite ramp");
}

}  // namespace stuntman::geometry
