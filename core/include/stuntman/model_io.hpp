// Character model files: the YAML format (docs/model_format.md), URDF import/export, validation,
// and a human-readable summary for `stuntman model FILE`.
//
// Every loader throws stuntman::ModelError with a Location (file, 1-based line and column, key
// path such as "bodies[3].inertia") and a message that says what was expected and what was found.
// A loaded model is validated and ordered: bodies[i] is moved by joints[i], parents come first.
#pragma once

#include "stuntman/model_description.hpp"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace stuntman {

// Loads a .yaml/.yml or .urdf model file (chosen by extension); validates it.
ModelDescription loadModelFile(const std::string& path);

// Parses model YAML text. fileName is used in messages and stored as sourceFile.
ModelDescription parseModelYaml(const std::string& text, const std::string& fileName);

// Throws ModelError if the model breaks a rule of docs/model_format.md (positive mass, symmetric
// positive-definite inertia obeying the triangle inequality, unique names, one root, parents first,
// lower < upper, DOF and axis counts matching joint types, groups naming existing bodies...).
// Key paths in messages index the model's own (ordered) lists.
void validateModel(const ModelDescription& model);

// Reorders bodies and joints so that bodies[i] is moved by joints[i] and parents come first.
// Throws ModelError on a missing or second root, a cycle, or a body moved by no or two joints.
void sortModel(ModelDescription& model);

// URDF. Multi-DOF rotational joints (rot2, rot3, ball) become chains of revolute joints through
// massless links named "<joint>__dof1", "<joint>__dof2"; parseUrdf folds such chains back.
// Stuntman-only data (contact points, groups, gains, rest angles, root type) is kept in
// <stuntman_*> elements that other URDF readers ignore.
std::string modelToUrdf(const ModelDescription& model);
ModelDescription parseUrdf(const std::string& text, const std::string& fileName);
void writeUrdf(const ModelDescription& model, const std::string& path);

// The model's neutral standing pose: root at (0, standingRootHeight, 0), every joint coordinate 0.
struct StandingPose {
  std::vector<Eigen::Isometry3d> X_world_body;  // one per body, world frame (y up), m
  Vec3 com = Vec3::Zero();                      // whole-body centre of mass, m
  double lowestContactHeight = 0.0;             // min y over all contact points, m (soles: 0)
};
StandingPose computeStandingPose(const ModelDescription& model);

// Multi-line summary: name, DOF count, bodies, joints with per-DOF limits, total mass, standing
// root height and standing COM height.
std::string describeModel(const ModelDescription& model);

}  // namespace stuntman
