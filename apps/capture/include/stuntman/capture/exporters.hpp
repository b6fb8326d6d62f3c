// Exports of recorded motion:
//   glTF 2.0 binary (.glb): one node per body under one node per system, each body carrying its
//     visual meshes (collision shapes when it has none) in the body frame and two LINEAR channels,
//     translation and rotation, giving its world pose over time. Times start at 0. Imports into
//     Blender (File > Import > glTF 2.0) as animated objects.
//   BVH motion capture: the model's joint tree (one BVH joint per body, at the body's joint), the
//     root with 6 channels (X/Y/Zposition, then Zrotation Xrotation Yrotation), every other joint
//     with 3 (Zrotation Xrotation Yrotation), degrees, offsets in the world-aligned rest pose (the
//     model's standing pose), metres. Frame Time = 1 / the sample rate.
//   CSV: one row per sample per system: time, system, every position coordinate q, every velocity
//     v, centre of mass and its velocity, total contact force and contact count.
// Every file is written under a temporary name and renamed into place. Errors: stuntman::Error.
#pragma once

#include "stuntman/capture/motion_clip.hpp"
#include "stuntman/render/mesh.hpp"

#include <span>
#include <string>

namespace stuntman::capture {

void writeGltfAnimation(const std::string& path, std::span<const MotionClip> clips, render::MeshCache& meshes);
// BVH of one clip; its samples must be evenly spaced (the frame time is the mean spacing).
void writeBvh(const std::string& path, const MotionClip& clip);
void writeCsv(const std::string& path, std::span<const MotionClip> clips);

// Column names of the position and velocity coordinates of `model`, in System::q / v order:
// a DOF's own name where a joint has one coordinate per DOF; "<joint>.qx" ... for quaternions.
std::vector<std::string> positionNames(const ModelDescription& model);
std::vector<std::string> velocityNames(const ModelDescription& model);

}  // namespace stuntman::capture
