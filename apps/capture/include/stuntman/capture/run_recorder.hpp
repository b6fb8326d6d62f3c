// Headless capture of a run: PNG frames and video rendered under OSMesa, and exports of the motion
// (glTF, BVH, CSV), for `stuntman run`.
//
//   stuntman run SCENE --render DIR [--fps 30] [--size 1280x720] [--video out.mp4]
//                      [--gltf out.glb] [--bvh out.bvh] [--csv out.csv]
//                      [--camera YAW,PITCH,DISTANCE] [--camera-target X,Y,Z] [--follow SYSTEM]
//
// Usage from a front end:
//   RunRecorder rec(world, parseCaptureOptions(args));   // checks options, says what it will do
//   rec.frame();                                          // at t = 0, then after every step (or
//   world.runUntil(T, [&](double) { rec.frame(); });      //   control step): samples when due
//   rec.finish();                                         // writes the files, reports them
#pragma once

#include "stuntman/render/renderer.hpp"
#include "stuntman/world.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stuntman::capture {

struct CaptureOptions {
  std::string renderDir;      // --render DIR: PNG frames DIR/frame_000000.png ...
  std::string video;          // --video FILE (.mp4 .mov .mkv), needs ffmpeg
  std::string gltf;           // --gltf FILE.glb
  std::string bvh;            // --bvh FILE.bvh
  std::string csv;            // --csv FILE.csv
  double fps = 30.0;          // --fps: frames and samples per simulated second
  int width = 1280, height = 720;  // --size WxH
  // Camera: following the first character (or --follow SYSTEM) from its right side, unless a fixed
  // target is given. --camera takes degrees and metres.
  std::optional<double> yawDeg, pitchDeg, distance;
  std::optional<Vec3> target;  // --camera-target: a fixed camera
  std::string followSystem;
  render::RenderOptions render;  // overlays: all on

  bool any() const { return !renderDir.empty() || !video.empty() || !gltf.empty() || !bvh.empty() || !csv.empty(); }
  bool needsRendering() const { return !renderDir.empty() || !video.empty(); }
};

// Reads the options above from a command line, ignoring every other argument. Throws
// stuntman::Error on a bad value ("--size: expected WxH such as 1280x720, found '12x'").
CaptureOptions parseCaptureOptions(const std::vector<std::string>& args);
// The option names above that take a value (for the CLI's positional-argument scan).
const std::vector<std::string>& captureValueOptions();
// Usage lines for the CLI's help text.
const char* captureUsage();

class RunRecorder {
 public:
  // Checks the options, creates the frame folder, opens the offscreen context and ffmpeg as needed.
  // Throws stuntman::Error for what cannot work (bad folder, no OSMesa); a missing ffmpeg is only
  // reported (through onMessage) and the video skipped.
  RunRecorder(World& world, const CaptureOptions& options,
              std::function<void(const std::string&)> onMessage = {});
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  // Samples (and renders) when the world's time has reached the next frame time; cheap otherwise.
  void frame();
  // Writes the exports, closes the video; reports each file. Idempotent.
  void finish();

  int framesRendered() const;
  int samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stuntman::capture
