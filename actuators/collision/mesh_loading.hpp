// Triangle meshes for collision: a glTF file's triangles as an FCL bounding-volume hierarchy.
#pragma once

#include "stuntman/model_description.hpp"

#include <fcl/geometry/collision_geometry.h>

#include <memory>

namespace stuntman::contact {

// The triangles of the glTF (.gltf or .glb) file of a mesh shape, resolved against the model
// file's folder, in the shape's frame (node transforms of the file's default scene applied), as
// an fcl::BVHModel<OBBRSS>. Throws ModelError naming the file when it cannot be read or holds no
// triangles.
std::shared_ptr<fcl::CollisionGeometryd> loadMeshGeometry(const ModelDescription& model, const ShapeDescription& shape);

}  // namespace stuntman::contact
