// The points of a model that can touch the ground: its named contact points and, on request, points
// and spheres taken from its collision shapes. Built once at init from the ModelDescription.
//
// A source is a sphere of `radius` around `local` in the body frame (radius 0: a point). Its
// witness against a solid is the sphere's deepest point, centre - radius·n, with n the solid's
// normal at the centre; that is exact for a sphere against any solid with an exact distance.
#pragma once

#include "stuntman/model_description.hpp"

#include <string>
#include <vector>

namespace stuntman::contact {

struct ContactSource {
  int body = -1;                 // body index in the model
  Vec3 local = Vec3::Zero();     // centre in the body frame, m
  double radius = 0.0;           // m; 0 for a contact point
  std::string label;             // "foot_l.heel", "ball.sphere", "box.corner3", ...
};

enum class ShapeUse {
  None,  // contact points only
  Auto,  // shapes of the bodies that have no contact points (props: balls, boxes)
  All,   // every body's shapes as well as its contact points
};

// Contact points (when `points`), then shape sources per `shapes`: a sphere gives itself, a
// capsule the two spheres of its ends, a box its eight corners. Meshes give nothing (their
// bodies need contact points; docs/contact.md).
std::vector<ContactSource> contactSources(const ModelDescription& model, bool points, ShapeUse shapes);

}  // namespace stuntman::contact
