// `box`: an oriented box standing on the scene — a 40 cm seat, a platform, a wall, a table.
//
// Centred on `center`, full extents `size` along its own x, y, z, turned by `yaw` about the
// world's y. Exact signed distance from signed_distance.cpp (boxSample).
#include "geometry_types.hpp"
#include "signed_distance.hpp"

#include "stuntman/plugin.hpp"

namespace stuntman::geometry {

namespace {

class Box : public Geometry {
 public:
  void configure(const Params& p) override {
    const Vec3 size = p.getVec3("size");
    if ((size.array() <= 0.0).any())
      throw SceneError(p.where("size"), "every extent of 'size' must be positive (m)");
    half_ = 0.5 * size;
    frame_ = PrismFrame::yawed(p.getVec3("center"), p.getDouble("yaw"));
    // The box as a prism: its x-y rectangle extruded along its z.
    rect_ = {Vec2(-half_.x(), -half_.y()), Vec2(half_.x(), -half_.y()), Vec2(half_.x(), half_.y()),
             Vec2(-half_.x(), half_.y())};
  }

  SurfaceSample sample(const Vec3& x) const override { return boxSample(frame_, half_, x); }

  void triangulate(std::vector<Vec3>& vertices, std::vector<int>& indices) const override {
    appendConvexPrism(frame_, rect_, half_.z(), vertices, indices);
  }
  void bounds(Vec3& lo, Vec3& hi) const override { prismBounds(frame_, rect_, half_.z(), lo, hi); }

 private:
  PrismFrame frame_;
  Vec3 half_ = Vec3::Constant(0.2);
  std::vector<Vec2> rect_;
};

const ParamDecl kParams[] = {
    {"center", STUNTMAN_PARAM_VEC3, "[0, 0.2, 0]", "m", 1, 0, "centre of the box (world)"},
    {"size", STUNTMAN_PARAM_VEC3, "[0.4, 0.4, 0.4]", "m", 1, 0, "full extents along the box's x, y, z"},
    {"yaw", STUNTMAN_PARAM_DOUBLE, "0", "rad", 1, 0, "rotation about the world's y"},
};

}  // namespace

StuntmanTypeInfo boxType() {
  return STUNTMAN_TYPE(Geometry, "box", Box, kParams, "an oriented box (seat, platform, wall)");
}

}  // namespace stuntman::geometry
