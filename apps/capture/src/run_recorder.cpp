#include "stuntman/capture/run_recorder.hpp"

#include "stuntman/capture/exporters.hpp"
#include "stuntman/capture/motion_clip.hpp"
#include "stuntman/capture/video_encoder.hpp"
#include "stuntman/error.hpp"
#include "stuntman/render/offscreen_context.hpp"
#include "stuntman/render/overlays.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace stuntman::capture {

namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

std::vector<double> numbers(const std::string& option, const std::string& text, size_t count) {
  std::vector<double> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    try {
      size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      out.clear();
      break;
    }
  }
  if (out.size() != count)
    throw Error(option + ": expected " + std::to_string(count) + " comma-separated numbers, found '" + text + "'");
  return out;
}

}  // namespace

const std::vector<std::string>& captureValueOptions() {
  static const std::vector<std::string> names = {"--render", "--video", "--gltf", "--bvh", "--csv", "--fps",
                                                 "--size", "--camera", "--camera-target", "--follow"};
  return names;
}

const char* captureUsage() {
  return "      [--render DIR] [--fps 30] [--size 1280x720] [--video FILE.mp4]\n"
         "      [--gltf FILE.glb] [--bvh FILE.bvh] [--csv FILE.csv]\n"
         "      [--camera YAW,PITCH,DISTANCE] [--camera-target X,Y,Z] [--follow SYSTEM]\n"
         "                                                  capture frames, video and motion exports\n";
}

CaptureOptions parseCaptureOptions(const std::vector<std::string>& args) {
  CaptureOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    bool valued = false;
    for (const auto& n : captureValueOptions()) valued = valued || n == a;
    if (!valued) continue;
    if (i + 1 >= args.size()) throw Error("option " + a + " needs a value");
    const std::string& v = args[++i];
    if (a == "--render") o.renderDir = v;
    else if (a == "--video") o.video = v;
    else if (a == "--gltf") o.gltf = v;
    else if (a == "--bvh") o.bvh = v;
    else if (a == "--csv") o.csv = v;
    else if (a == "--follow") o.followSystem = v;
    else if (a == "--fps") {
      const double fps = numbers(a, v, 1)[0];
      if (!(fps > 0 && fps <= 1000)) throw Error("--fps: expected a rate in (0, 1000] per second, found '" + v + "'");
      o.fps = fps;
    } else if (a == "--size") {
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 || h < 16 || w > 8192 ||
          h > 8192)
        throw Error("--size: expected WxH such as 1280x720 (16..8192), found '" + v + "'");
      o.width = w;
      o.height = h;
    } else if (a == "--camera") {
      const auto c = numbers(a, v, 3);
      o.yawDeg = c[0];
      o.pitchDeg = c[1];
      o.distance = c[2];
      if (!(c[2] > 0)) throw Error("--camera: the distance must be positive, found '" + v + "'");
    } else if (a == "--camera-target") {
      const auto c = numbers(a, v, 3);
      o.target = Vec3(c[0], c[1], c[2]);
    }
  }
  return o;
}

struct RunRecorder::Impl {
  World& world;
  CaptureOptions options;
  std::function<void(const std::string&)> say;
  MotionRecorder motion;
  std::unique_ptr<render::OffscreenContext> context;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<VideoEncoder> video;
  render::Camera camera;
  const System* followed = nullptr;
  double startTime = 0.0;
  long nextFrame = 0;
  int rendered = 0, sampled = 0;
  bool finished = false;

  Impl(World& w, const CaptureOptions& o, std::function<void(const std::string&)> onMessage)
      : world(w), options(o), say(std::move(onMessage)) {
    if (!say) say = [](const std::string& line) {
      std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    };
    startTime = world.time();
    if (!options.renderDir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(options.renderDir, ec);
      if (ec) throw Error("--render " + options.renderDir + ": cannot create the folder: " + ec.message());
    }
    // Which character the camera follows.
    for (const auto& s : world.systems())
      if (s->model() && (options.followSystem.empty() ? true : s->name() == options.followSystem)) {
        followed = s.get();
        break;
      }
    if (!options.followSystem.empty() && !followed)
      throw Error("--follow: no system named '" + options.followSystem + "' with a model");
    if (!options.video.empty() && VideoEncoder::findFfmpeg().empty()) {
      say("capture: --video " + options.video +
          ": ffmpeg is not installed (apt-get install ffmpeg, or set STUNTMAN_FFMPEG) - the video will NOT be written");
      options.video.clear();
    }
    if (options.needsRendering()) {
      context = std::make_unique<render::OffscreenContext>(options.width, options.height);
      renderer = std::make_unique<render::Renderer>(render::OffscreenContext::getProcAddress());
      camera = render::defaultCamera(world);
      if (options.yawDeg) camera.yaw = *options.yawDeg * kRadPerDeg;
      if (options.pitchDeg) camera.pitch = *options.pitchDeg * kRadPerDeg;
      if (options.distance) camera.distance = *options.distance;
      if (options.target) camera.target = *options.target;
      else if (const Vec3* c = followPoint()) camera.target = *c;
      if (!options.video.empty())
        video = std::make_unique<VideoEncoder>(options.video, options.width, options.height, options.fps);
      say("capture: rendering " + std::to_string(options.width) + "x" + std::to_string(options.height) + " at " +
          std::to_string(int(std::lround(options.fps))) + " fps with " + renderer->glVersion());
    }
  }

  // The point the camera follows; null when there is no character.
  std::optional<Vec3> focus;
  const Vec3* followPoint() {
    if (!followed) return nullptr;
    focus = render::characterFocus(world, followed);
    return focus ? &*focus : nullptr;
  }

  void capture() {
    motion.sample(world);
    ++sampled;
    if (!renderer) return;
    context->makeCurrent();
    if (!options.target)
      if (const Vec3* c = followPoint()) camera.follow(*c, 1.0 / options.fps, 3.0);
    renderer->render(world, camera, options.width, options.height, options.render);
    const render::Image img = renderer->readPixels(options.width, options.height);
    if (!options.renderDir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", rendered);
      render::writePng((std::filesystem::path(options.renderDir) / name).string(), img);
    }
    if (video) video->addFrame(img);
    ++rendered;
  }
};

RunRecorder::RunRecorder(World& world, const CaptureOptions& options, std::function<void(const std::string&)> onMessage)
    : impl_(std::make_unique<Impl>(world, options, std::move(onMessage))) {}

RunRecorder::~RunRecorder() = default;

void RunRecorder::frame() {
  Impl& r = *impl_;
  if (r.finished) return;
  // Frame k is due at start + k / fps; catch up at most one frame per call (no duplicate frames).
  const double due = r.startTime + double(r.nextFrame) / r.options.fps;
  if (r.world.time() + 1e-9 < due) return;
  r.capture();
  r.nextFrame = long(std::floor((r.world.time() - r.startTime) * r.options.fps + 1e-6)) + 1;
}

void RunRecorder::finish() {
  Impl& r = *impl_;
  if (r.finished) return;
  r.finished = true;
  const auto& clips = r.motion.clips();
  if (!r.options.renderDir.empty())
    r.say("capture: wrote " + std::to_string(r.rendered) + " frames to " + r.options.renderDir + "/frame_*.png");
  if (r.video) {
    r.video->finish();
    r.say("capture: wrote " + r.options.video + " (" + std::to_string(r.video->frames()) + " frames)");
  }
  if (!r.options.gltf.empty() || !r.options.bvh.empty() || !r.options.csv.empty()) {
    if (clips.empty()) throw Error("capture: no character was recorded: nothing to export");
  }
  if (!r.options.gltf.empty()) {
    render::MeshCache meshes;
    writeGltfAnimation(r.options.gltf, clips, meshes);
    r.say("capture: wrote " + r.options.gltf + " (" + std::to_string(clips.size()) + " system(s), " +
          std::to_string(clips.front().size()) + " samples)");
  }
  if (!r.options.bvh.empty()) {
    const MotionClip* clip = &clips.front();
    for (const auto& c : clips)
      if (r.followed && c.systemName == r.followed->name()) clip = &c;
    writeBvh(r.options.bvh, *clip);
    r.say("capture: wrote " + r.options.bvh + " (" + clip->systemName + ", " + std::to_string(clip->size()) + " frames)");
  }
  if (!r.options.csv.empty()) {
    writeCsv(r.options.csv, clips);
    r.say("capture: wrote " + r.options.csv);
  }
}

int RunRecorder::framesRendered() const { return impl_->rendered; }
int RunRecorder::samples() const { return impl_->sampled; }

}  // namespace stuntman::capture
