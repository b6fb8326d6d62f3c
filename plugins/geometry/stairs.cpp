// `stairs`: a solid flight of `count` steps going up along `direction` from `position`.
//
// Cross-section (a along the horizontal direction, b up, from `position` at the foot of the
// first riser, on its floor): step k (1..count) has its tread at b = k·rise over
// a in [(k-1)·run, k·run]; the flight is solid down to b = 0 and `width` wide, centred across.
// The profile polygon, counter-clockwise:
//   (0,0) (count·run, 0) then for k = count..1: (k·run, k·rise) ((k-1)·run, k·rise)
// extruded over |c| <= width/2. Its signed distance is exact everywhere (prismSample): the union
// of per-step boxes would give the same outside but a wrong depth and normal inside, next to the
// faces the boxes share (a heel under a tread near the next riser would be pushed into that
// riser).
//
// Default step: rise 0.17 m, run 0.28 m, inside the limits of the International Residential Code
// (IRC 2018 R311.7.5: riser at most 196 mm, tread at least 254 mm).
#include "geometry_types.hpp"
#include "signed_distance.hpp"

#include "stuntman/plugin.hpp"

namespace stuntman::geometry {

namespace {

class Stairs : public Geometry {
 public:
  void configure(const Params& p) override {
    const double rise = p.getDouble("rise"), run = p.getDouble("run");
    const int count = p.getInt("count");
    frame_ = PrismFrame::horizontal(p.getVec3("position"), p.getVec3("direction"));
    halfWidth_ = 0.5 * p.getDouble("width");
    profile_.clear();
    profile_.push_back(Vec2(0.0, 0.0));
    profile_.push_back(Vec2(count * run, 0.0));
    for (int k = count; k >= 1; --k) {
      profile_.push_back(Vec2(k * run, k * rise));
      profile_.push_back(Vec2((k - 1) * run, k * rise));
    }
    // For drawing the caps: one convex column per step.
    columns_.clear();
    for (int k = 1; k <= count; ++k)
      columns_.push_back({Vec2((k - 1) * run, 0.0), Vec2(k * run, 0.0), Vec2(k * run, k * rise),
                          Vec2((k - 1) * run, k * rise)});
  }

  SurfaceSample sample(const Vec3& x) const override { return prismSample(frame_, profile_, halfWidth_, x); }

  void triangulate(std::vector<Vec3>& vertices, std::vector<int>& indices) const override {
    appendPrism(frame_, profile_, columns_, halfWidth_, vertices, indices);
  }
  void bounds(Vec3& lo, Vec3& hi) const override { prismBounds(frame_, profile_, halfWidth_, lo, hi); }

 private:
  PrismFrame frame_;
  double halfWidth_ = 0.6;
  std::vector<Vec2> profile_;
  std::vector<std::vector<Vec2>> columns_;
};

const ParamDecl kParams[] = {
    {"position", STUNTMAN_PARAM_VEC3, "[0, 0, 0]", "m", 1, 0, "foot of the first riser, on its floor, mid-width"},
    {"direction", STUNTMAN_PARAM_VEC3, "[1, 0, 0]", "", 1, 0, "horizontal direction going up the flight"},
    {"rise", STUNTMAN_PARAM_DOUBLE, "0.17", "m", 0.001, 10, "height of each step"},
    {"run", STUNTMAN_PARAM_DOUBLE, "0.28", "m", 0.001, 10, "depth of each tread"},
    {"count", STUNTMAN_PARAM_INT, "5", "", 1, 1000, "number of steps"},
    {"width", STUNTMAN_PARAM_DOUBLE, "1.2", "m", 0.001, 1000, "width across the flight"},
};

}  // namespace

StuntmanTypeInfo stairsType() {
  return STUNTMAN_TYPE(Geometry, "stairs", Stairs, kParams, "a solid flight of steps");
}

}  // namespace stuntman::geometry
