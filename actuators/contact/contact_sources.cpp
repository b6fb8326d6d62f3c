// Contact sources from a model: its contact points, and sphere or corner points of its shapes.
//
// Capsules follow model_description.hpp: the two sphere centres are ±length/2 along the shape's
// local y. A box contributes its corners only: a box edge or face resting on a convex bump of the
// terrain can sink between corners (docs/contact.md lists this limit).
#include "contact_sources.hpp"

namespace stuntman::contact {

std::vector<ContactSource> contactSources(const ModelDescription& model, bool points, ShapeUse shapes) {
  std::vector<ContactSource> out;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const BodyDescription& body = model.bodies[b];
    const int bi = static_cast<int>(b);
    if (points)
      for (const auto& cp : body.contactPoints) {
        // Contact point names may already carry the body ("foot_l.heel") or not ("heel").
        const bool qualified = cp.name.find('.') != std::string::npos;
        out.push_back({bi, cp.position, 0.0, qualified ? cp.name : body.name + "." + cp.name});
      }
    const bool useShapes = shapes == ShapeUse::All || (shapes == ShapeUse::Auto && body.contactPoints.empty());
    if (!useShapes) continue;
    for (size_t s = 0; s < body.collision.size(); ++s) {
      const ShapeDescription& shape = body.collision[s];
      const std::string name = body.name + "." + shapeTypeName(shape.type) + std::to_string(s);
      switch (shape.type) {
        case ShapeType::Sphere:
          out.push_back({bi, shape.position, shape.radius, name});
          break;
        case ShapeType::Capsule:
          for (int end : {-1, 1}) {
            const Vec3 centre = shape.position + shape.rotation * Vec3(0.0, 0.5 * end * shape.length, 0.0);
            out.push_back({bi, centre, shape.radius, name + (end < 0 ? ".bottom" : ".top")});
          }
          break;
        case ShapeType::Box:
          for (int k = 0; k < 8; ++k) {
            const Vec3 corner(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
            out.push_back({bi, shape.position + shape.rotation * Vec3(corner.cwiseProduct(shape.size)), 0.0,
                           name + ".corner" + std::to_string(k)});
          }
          break;
        case ShapeType::Mesh:
          break;
      }
    }
  }
  return out;
}

}  // namespace stuntman::contact
