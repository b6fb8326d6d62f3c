// Motion export read back by independent readers: glTF with tinygltf (and the GLB container by
// hand), BVH by a small parser here whose forward kinematics must give back the recorded body
// positions, CSV by column; and headless capture of a run (frames, ffmpeg, temporary names).
#include "stuntman/capture/exporters.hpp"
#include "stuntman/capture/run_recorder.hpp"
#include "stuntman/capture/video_encoder.hpp"
#include "stuntman/model_io.hpp"
#include "stuntman/render/pose_system.hpp"

#include <catch2/catch.hpp>
#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace stuntman;
using namespace stuntman::capture;
namespace fs = std::filesystem;

namespace {

const std::string kSource = STUNTMAN_SOURCE_DIR;
const std::string kOut = std::string(STUNTMAN_BINARY_DIR) + "/tests/apps/output/export";
constexpr double kRate = 30.0;  // samples per second

std::string out(const std::string& name) {
  fs::create_directories(kOut);
  return kOut + "/" + name;
}

// A world stepping at the sample rate with one posed character.
std::unique_ptr<World> poseWorld(const std::string& model) {
  WorldSettings settings;
  settings.timestep = 1.0 / kRate;
  settings.controlStep = 1.0 / kRate;
  auto w = std::make_unique<World>(settings);
  Instance<System> s(new render::PoseSystem(loadModelFile(kSource + "/assets/models/" + model + ".yaml")), InstanceDeleter{});
  s->setIdentity(model, "pose");
  w->add(std::move(s));
  w->init();
  return w;
}

// Moves the character at time t: legs and arms swing, the root walks forward, turns and rocks.
void animate(render::PoseSystem& s, double t) {
  const ModelDescription& m = *s.model();
  for (const char* dof : {"hip_l.flex", "knee_l.flex", "shoulder_l.flex", "waist.flex", "neck.flex"})
    if (int i = s.coordinateIndex(dof); i >= 0) s.q[i] = 0.5 * std::sin(3 * t) + (std::string(dof) == "knee_l.flex" ? 0.6 : 0);
  const JointDescription& root = m.joints[0];
  if (root.type == JointType::Planar) {
    s.q[0] = 0.8 * t;
    s.q[2] = 0.3 * std::sin(2 * t);
  } else if (root.type == JointType::Free) {
    s.q[0] = 0.8 * t;
    s.q[1] = 0.05 * std::sin(5 * t);
    const Quat turn(Eigen::AngleAxisd(1.5 * t, Vec3::UnitY()) * Eigen::AngleAxisd(0.2 * std::sin(4 * t), Vec3::UnitX()));
    s.q.segment<4>(3) = turn.coeffs();  // x, y, z, w
  }
  s.refresh(1.0 / kRate);
}

std::unique_ptr<World> record(const std::string& model, int frames, MotionRecorder& rec) {
  auto w = poseWorld(model);
  auto& s = dynamic_cast<render::PoseSystem&>(*w->systems()[0]);
  for (int k = 0; k < frames; ++k) {
    if (k > 0) w->step();
    animate(s, w->time());
    rec.sample(*w);
  }
  return w;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A minimal BVH reader: joints with offsets and channels, then the frames.
struct BvhJoint {
  std::string name;
  int parent = -1;
  Vec3 offset = Vec3::Zero();
  std::vector<std::string> channels;
};
struct Bvh {
  std::vector<BvhJoint> joints;
  int frames = 0;
  double frameTime = 0;
  std::vector<std::vector<double>> motion;
  size_t channelCount() const {
    size_t n = 0;
    for (const auto& j : joints) n += j.channels.size();
    return n;
  }
};

Bvh parseBvh(const std::string& text) {
  Bvh b;
  std::istringstream in(text);
  std::string word;
  std::vector<int> stack;
  bool endSite = false;
  in >> word;
  REQUIRE(word == "HIERARCHY");
  while (in >> word) {
    if (word == "ROOT" || word == "JOINT") {
      BvhJoint j;
      in >> j.name;
      j.parent = stack.empty() ? -1 : stack.back();
      b.joints.push_back(j);
    } else if (word == "End") {
      in >> word;  // Site
      endSite = true;
    } else if (word == "{") {
      if (!endSite) stack.push_back(int(b.joints.size()) - 1);
    } else if (word == "}") {
      if (endSite) endSite = false;
      else stack.pop_back();
    } else if (word == "OFFSET") {
      Vec3 o;
      in >> o.x() >> o.y() >> o.z();
      if (!endSite) b.joints.back().offset = o;
    } else if (word == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int i = 0; i < n; ++i) {
        in >> word;
        b.joints.back().channels.push_back(word);
      }
    } else if (word == "MOTION") {
      break;
    }
  }
  in >> word >> b.frames;  // Frames: N
  REQUIRE(word == "Frames:");
  in >> word >> word >> b.frameTime;  // Frame Time: T
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream l(line);
    std::vector<double> values;
    double v;
    while (l >> v) values.push_back(v);
    b.motion.push_back(values);
  }
  return b;
}

// World positions of every BVH joint at one frame (offsets in the parent frame, channels applied
// in their listed order).
std::vector<Vec3> bvhPositions(const Bvh& b, const std::vector<double>& frame) {
  std::vector<Mat3> R(b.joints.size());
  std::vector<Vec3> p(b.joints.size());
  size_t c = 0;
  for (size_t i = 0; i < b.joints.size(); ++i) {
    const BvhJoint& j = b.joints[i];
    Vec3 translation = j.offset;
    Mat3 local = Mat3::Identity();
    for (const std::string& ch : j.channels) {
      const double v = frame.at(c++);
      const int axis = ch[0] - 'X';
      if (ch.find("position") != std::string::npos) translation[axis] += v;
      else local = local * Eigen::AngleAxisd(v * M_PI / 180.0, Vec3::Unit(axis)).toRotationMatrix();
    }
    if (j.parent < 0) {
      p[i] = translation;
      R[i] = local;
    } else {
      p[i] = p[size_t(j.parent)] + R[size_t(j.parent)] * translation;
      R[i] = R[size_t(j.parent)] * local;
    }
  }
  return p;
}

}  // namespace

TEST_CASE("glTF export reads back with its nodes, channels, duration and unit quaternions", "[apps][export]") {
  MotionRecorder rec;
  const int frames = 46;
  auto w = record("skeleton", frames, rec);
  const MotionClip& clip = rec.clips().at(0);
  REQUIRE(clip.size() == size_t(frames));
  render::MeshCache meshes;
  const std::string path = out("skeleton.glb");
  writeGltfAnimation(path, rec.clips(), meshes);

  // The GLB container (spec §4.4): header, JSON chunk then BIN chunk, 4-byte aligned.
  const std::string bytes = readAll(path);
  REQUIRE(bytes.size() > 20);
  uint32_t header[5];
  std::memcpy(header, bytes.data(), sizeof header);
  CHECK(header[0] == 0x46546C67u);  // "glTF"
  CHECK(header[1] == 2u);
  CHECK(header[2] == bytes.size());
  CHECK(header[3] % 4 == 0);
  CHECK(header[4] == 0x4E4F534Au);  // "JSON"
  uint32_t bin[2];
  std::memcpy(bin, bytes.data() + 20 + header[3], sizeof bin);
  CHECK(bin[1] == 0x004E4942u);  // "BIN\0"
  CHECK(bin[0] % 4 == 0);
  for (const auto& f : fs::directory_iterator(kOut)) CHECK(f.path().filename().string().find(".tmp") == std::string::npos);

  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromFile(&m, &err, &warn, path));
  INFO(err << warn);
  CHECK(m.asset.version == "2.0");
  const ModelDescription& model = *clip.model;
  REQUIRE(m.nodes.size() == model.bodies.size() + 1);
  CHECK(m.nodes[0].name == "skeleton");
  CHECK(m.nodes[0].children.size() == model.bodies.size());
  CHECK(m.nodes[1].name == model.bodies[0].name);
  for (size_t b = 1; b < m.nodes.size(); ++b) CHECK(m.nodes[b].mesh >= 0);
  REQUIRE(m.animations.size() == 1);
  const tinygltf::Animation& a = m.animations[0];
  REQUIRE(a.channels.size() == 2 * model.bodies.size());

  auto floats = [&](int accessor) {
    const tinygltf::Accessor& acc = m.accessors.at(size_t(accessor));
    const tinygltf::BufferView& v = m.bufferViews.at(size_t(acc.bufferView));
    const int n = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
    std::vector<float> values(acc.count * size_t(n));
    std::memcpy(values.data(), m.buffers[0].data.data() + v.byteOffset + acc.byteOffset, values.size() * sizeof(float));
    return values;
  };
  for (const tinygltf::AnimationChannel& c : a.channels) {
    const tinygltf::AnimationSampler& s = a.samplers.at(size_t(c.sampler));
    CHECK(s.interpolation == "LINEAR");
    const tinygltf::Accessor& input = m.accessors.at(size_t(s.input));
    REQUIRE(input.maxValues.size() == 1);
    CHECK(input.minValues.at(0) == Approx(0.0));
    CHECK(input.maxValues[0] == Approx((frames - 1) / kRate));
    CHECK(input.count == size_t(frames));
    const std::vector<float> values = floats(s.output);
    const size_t body = size_t(c.target_node - 1);
    if (c.target_path == "rotation") {
      REQUIRE(values.size() == 4 * size_t(frames));
      for (size_t k = 0; k < size_t(frames); ++k) {
        const Eigen::Vector4f q(values[4 * k], values[4 * k + 1], values[4 * k + 2], values[4 * k + 3]);
        CHECK(std::abs(q.norm() - 1.0f) < 1e-5f);
        const Quat exported{double(q[3]), double(q[0]), double(q[1]), double(q[2])};
        CHECK(exported.angularDistance(clip.poses[k][body].rotation) < 1e-5);
      }
    } else {
      REQUIRE(c.target_path == "translation");
      REQUIRE(values.size() == 3 * size_t(frames));
      const size_t k = size_t(frames) - 1;
      CHECK((Eigen::Vector3f(values[3 * k], values[3 * k + 1], values[3 * k + 2]).cast<double>() -
             clip.poses[k][body].position).norm() < 1e-5);
    }
  }
  // Every POSITION accessor has the bounds the spec requires.
  for (const auto& mesh : m.meshes)
    for (const auto& p : mesh.primitives) CHECK(m.accessors.at(size_t(p.attributes.at("POSITION"))).minValues.size() == 3);
}

TEST_CASE("BVH export parses back and its kinematics give the recorded positions", "[apps][export]") {
  for (const char* name : {"robot", "skeleton"}) {
    MotionRecorder rec;
    const int frames = 31;
    auto w = record(name, frames, rec);
    const MotionClip& clip = rec.clips().at(0);
    const std::string path = out(std::string(name) + ".bvh");
    writeBvh(path, clip);
    const Bvh b = parseBvh(readAll(path));
    const ModelDescription& m = *clip.model;
    INFO(name);
    REQUIRE(b.joints.size() == m.bodies.size());
    CHECK(b.joints[0].channels.size() == 6);
    CHECK(b.channelCount() == 6 + 3 * (m.bodies.size() - 1));
    CHECK(b.frames == frames);
    CHECK(b.frameTime == Approx(1.0 / kRate).epsilon(1e-5));
    REQUIRE(b.motion.size() == size_t(frames));
    for (const auto& line : b.motion) CHECK(line.size() == b.channelCount());
    // Forward kinematics of the BVH against the recorded body origins.
    double worst = 0;
    for (size_t k = 0; k < size_t(frames); ++k) {
      const std::vector<Vec3> p = bvhPositions(b, b.motion[k]);
      for (size_t j = 0; j < b.joints.size(); ++j) {
        const int body = m.bodyIndex(b.joints[j].name);
        REQUIRE(body >= 0);
        worst = std::max(worst, (p[j] - clip.poses[k][size_t(body)].position).norm());
      }
    }
    CHECK(worst < 1e-4);
  }
}

TEST_CASE("CSV export has a named column per coordinate and a row per sample", "[apps][export]") {
  MotionRecorder rec;
  auto w = record("robot", 10, rec);
  const std::string path = out("robot.csv");
  writeCsv(path, rec.clips());
  std::istringstream in(readAll(path));
  std::string header, line;
  std::getline(in, header);
  const ModelDescription& m = *rec.clips()[0].model;
  const size_t columns = size_t(std::count(header.begin(), header.end(), ',')) + 1;
  CHECK(columns == 2 + size_t(m.positionCount() + m.dofCount()) + 8);
  CHECK_THAT(header, Catch::StartsWith("time,system,q:root.x,q:root.y,q:root.pitch") && Catch::Contains("v:knee_l.flex") &&
                         Catch::EndsWith("com_x,com_y,com_z,com_vx,com_vy,com_vz,contact_force,contact_count"));
  int rows = 0;
  while (std::getline(in, line)) {
    CHECK(size_t(std::count(line.begin(), line.end(), ',')) + 1 == columns);
    CHECK(std::stod(line) == Approx(rows / kRate));
    ++rows;
  }
  CHECK(rows == 10);
}

TEST_CASE("headless capture writes frames and exports, and says when ffmpeg is missing", "[apps][capture]") {
  auto w = poseWorld("robot");
  auto& s = dynamic_cast<render::PoseSystem&>(*w->systems()[0]);
  const std::string dir = out("frames");
  fs::remove_all(dir);
  setenv("STUNTMAN_FFMPEG", (kOut + "/no-such-ffmpeg").c_str(), 1);
  const CaptureOptions o = parseCaptureOptions({"scene.yaml", "--render", dir, "--fps", "10", "--size", "160x96",
                                                "--video", out("run.mp4"), "--gltf", out("run.glb"), "--bvh",
                                                out("run.bvh"), "--csv", out("run.csv"), "--quiet"});
  CHECK(o.width == 160);
  CHECK(o.height == 96);
  std::vector<std::string> messages;
  fs::remove(out("run.mp4"));
  {
    RunRecorder r(*w, o, [&](const std::string& m) { messages.push_back(m); });
    r.frame();
    // One simulated second at 30 Hz steps, 10 frames per second: frames at t = 0, 0.1, ..., 1.0.
    for (int k = 0; k < 30; ++k) {
      w->step();
      animate(s, w->time());
      r.frame();
    }
    r.finish();
    CHECK(r.framesRendered() == 11);
  }
  CHECK(fs::exists(dir + "/frame_000000.png"));
  CHECK(fs::exists(dir + "/frame_000010.png"));
  CHECK_FALSE(fs::exists(dir + "/frame_000011.png"));
  for (const char* f : {"run.glb", "run.bvh", "run.csv"}) CHECK(fs::exists(out(f)));
  CHECK_FALSE(fs::exists(out("run.mp4")));
  bool told = false;
  for (const auto& m : messages) told = told || m.find("ffmpeg is not installed") != std::string::npos;
  CHECK(told);
  for (const auto& f : fs::directory_iterator(dir)) CHECK(f.path().filename().string().find(".tmp") == std::string::npos);
  const render::Image first = render::readPng(dir + "/frame_000000.png");
  CHECK(first.width == 160);
  CHECK(first.height == 96);
  unsetenv("STUNTMAN_FFMPEG");
}

TEST_CASE("video frames go to ffmpeg through a pipe and the file appears when it is done", "[apps][capture]") {
  // A stand-in ffmpeg that copies its input to its last argument (the temporary file).
  const std::string fake = out("fake_ffmpeg.sh");
  {
    std::ofstream f(fake);
    f << "#!/bin/sh\nfor last; do :; done\ncat > \"$last\"\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  setenv("STUNTMAN_FFMPEG", fake.c_str(), 1);
  const std::string video = out("fake.mp4");
  fs::remove(video);
  {
    VideoEncoder v(video, 8, 4, 25);
    render::Image img;
    img.width = 8;
    img.height = 4;
    img.rgba.assign(8 * 4 * 4, 200);
    for (int i = 0; i < 3; ++i) v.addFrame(img);
    CHECK_FALSE(fs::exists(video));
    v.finish();
  }
  REQUIRE(fs::exists(video));
  CHECK(fs::file_size(video) == 3 * 8 * 4 * 4);
  CHECK_THROWS_WITH(VideoEncoder(out("x.avi"), 8, 4, 25), Catch::Contains("unknown video extension"));
  unsetenv("STUNTMAN_FFMPEG");
}

TEST_CASE("a real ffmpeg encodes the frames into an MP4 that ffprobe reads back", "[apps][capture]") {
  // scripts/deps.sh installs ffmpeg (with ffprobe): video capture is part of the product.
  REQUIRE_FALSE(VideoEncoder::findFfmpeg().empty());
  const std::string video = out("real.mp4");
  fs::remove(video);
  {
    VideoEncoder v(video, 64, 48, 25);  // yuv420p needs even sizes
    render::Image img;
    img.width = 64;
    img.height = 48;
    for (int i = 0; i < 12; ++i) {
      img.rgba.assign(64 * 48 * 4, static_cast<uint8_t>(20 * i));  // a fade: frames differ
      v.addFrame(img);
    }
    v.finish();
    CHECK(v.frames() == 12);
  }
  REQUIRE(fs::exists(video));
  const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=width,height,nb_read_frames -of csv=p=0 '" + video + "'";
  FILE* p = popen(probe.c_str(), "r");
  REQUIRE(p != nullptr);
  char line[128] = {};
  const bool read = std::fgets(line, sizeof line, p) != nullptr;
  const int status = pclose(p);
  REQUIRE(read);
  CHECK(status == 0);
  CHECK(std::string(line).substr(0, std::string(line).find_last_not_of("\r\n") + 1) == "64,48,12");
}

TEST_CASE("capture options are checked", "[apps][capture]") {
  CHECK_THROWS_WITH(parseCaptureOptions({"--size", "12x"}), Catch::Contains("expected WxH"));
  CHECK_THROWS_WITH(parseCaptureOptions({"--fps", "-3"}), Catch::Contains("--fps"));
  CHECK_THROWS_WITH(parseCaptureOptions({"--camera", "1,2"}), Catch::Contains("3 comma-separated numbers"));
  CHECK_THROWS_WITH(parseCaptureOptions({"--render"}), Catch::Contains("needs a value"));
  const CaptureOptions o = parseCaptureOptions({"--camera", "20,10,5", "--camera-target", "0,1,0"});
  CHECK(*o.distance == Approx(5));
  CHECK(o.target->y() == Approx(1));
  CHECK_FALSE(o.any());
}
