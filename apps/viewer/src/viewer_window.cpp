// The viewer's window: GLFW + the shared renderer + Dear ImGui panels, and `viewCommand`.
#include "stuntman/viewer/viewer.hpp"

#include "stuntman/capture/video_encoder.hpp"
#include "stuntman/error.hpp"
#include "stuntman/render/overlays.hpp"
#include "stuntman/render/picking.hpp"
#include "stuntman/render/pose_system.hpp"
#include "stuntman/render/renderer.hpp"
#include "stuntman/scene.hpp"
#include "stuntman/viewer/console.hpp"
#include "stuntman/viewer/mouse_push.hpp"
#include "stuntman/viewer/playback.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <memory>
#include <optional>

namespace stuntman::viewer {

namespace {

const char* kUsage =
    "usage: stuntman view SCENE | --model FILE [--size WxH] [--paused] [--speed X]\n"
    "                     [--commands \"pause;step 10;help\"] [--script FILE]\n"
    "                     [--screenshot FILE.png] [--exit-after-frames N] [--no-ui]\n";

struct ViewerOptions {
  std::string scene, model;
  std::vector<std::string> commands;
  std::string screenshot;
  long exitAfterFrames = -1;
  int width = 1280, height = 720;
  bool ui = true, paused = false;
  double speed = 1.0;
};

constexpr size_t kPlotSamples = 600;  // 10 s at 60 samples per simulated second
constexpr double kPlotInterval = 1.0 / 60.0;

void* glfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

// A ring of plot samples for ImGui::PlotLines.
struct PlotRing {
  std::vector<float> values = std::vector<float>(kPlotSamples, 0.0f);
  size_t next = 0;
  size_t filled = 0;
  void add(float v) {
    values[next] = v;
    next = (next + 1) % values.size();
    filled = std::min(filled + 1, values.size());
  }
  float latest() const { return filled ? values[(next + values.size() - 1) % values.size()] : 0.0f; }
};

class Viewer {
 public:
  explicit Viewer(ViewerOptions o) : opt_(std::move(o)) {}
  int run();

 private:
  void load();
  void registerVerbs();
  void frameInput(double dt);
  void updatePush();
  void sample();
  void drawUi();
  void playbackPanel();
  void consolePanel();
  void controllerPanel();
  void plotsPanel();
  void parametersPanel();
  void writeScreenshot(const std::string& path);
  void startRecording(const std::string& path);
  void stopRecording();
  const render::CharacterOverlay* firstCharacter(const render::SceneOverlay& ov) const {
    return ov.characters.empty() ? nullptr : &ov.characters.front();
  }

  ViewerOptions opt_;
  Registry registry_;  // outlives the world: its libraries hold the objects' code
  std::unique_ptr<World> world_;
  std::unique_ptr<Console> console_;
  std::unique_ptr<Playback> playback_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<render::Renderer> renderer_;
  render::Camera camera_;
  render::RenderOptions renderOptions_;
  render::MeshCache pickMeshes_;
  bool follow_ = true;
  std::optional<render::PickHit> hover_;
  std::optional<PushDrag> drag_;
  bool warnedNoPush_ = false;
  bool orbiting_ = false, panning_ = false;
  std::deque<std::string> pending_;
  std::string screenshotRequest_;
  std::unique_ptr<capture::VideoEncoder> video_;
  bool quit_ = false;
  PlotRing comHeight_, comSpeed_, contactForce_;
  double nextPlot_ = 0.0;
  char input_[512] = {};
  bool focusInput_ = true;
  std::map<std::string, std::string> paramEdits_;
  long frames_ = 0, framesAfterScript_ = 0;
  int fbWidth_ = 0, fbHeight_ = 0;
};

void Viewer::load() {
  if (!opt_.model.empty()) {
    world_ = render::makePoseWorld(opt_.model, "character");
  } else {
    loadScenePlugins(registry_, opt_.scene);
    world_ = loadScene(opt_.scene, registry_);
  }
  console_ = std::make_unique<Console>(*world_);
  // Console lines go to stdout too, so that a scripted run leaves a transcript.
  console_->onLine = [](const Console::Line& l) {
    std::printf("%s\n", l.text.c_str());
    std::fflush(stdout);
  };
  world_->onLog = [this](const LogEntry& e) { console_->addLog(e); };
  playback_ = std::make_unique<Playback>(*world_);
  playback_->speed = opt_.speed;
  playback_->onStep = [this] { sample(); };
  playback_->onDiverged = [this](const std::string& m) { console_->print(m, Console::Line::Kind::Error); };
  world_->paused = opt_.paused;
  camera_ = render::defaultCamera(*world_);
  nextPlot_ = world_->time();
  sample();
  registerVerbs();
}

void Viewer::registerVerbs() {
  auto add = [&](CommandSpec spec) {
    spec.owner = "viewer";
    try {
      world_->commands().add(std::move(spec));
    } catch (const Error& e) {
      console_->print(std::string("viewer: ") + e.what() + " (the scene's own verb is kept)", Console::Line::Kind::Error);
    }
  };
  add({"step", {{"count", ArgType::Integer, true}}, "pause and advance N integrator steps (default 1)", "",
       [this](World& w, const Command& c) {
         if (playback_->stepping()) throw CommandError("step: only from the console, not from inside a step");
         const long n = c.has(0) ? c.integer(0) : 1;
         if (n < 1 || n > 1000000) throw CommandError("step: N must be in 1..1000000, found " + c.word(0));
         w.paused = true;
         playback_->step(int(n));
       }});
  add({"screenshot", {{"file", ArgType::Word}}, "save the window as a PNG after this frame", "",
       [this](World&, const Command& c) { screenshotRequest_ = c.word(0); }});
  add({"record", {{"file", ArgType::Word, true}}, "start recording the window to a video (ffmpeg), or stop", "",
       [this](World&, const Command& c) {
         if (video_) stopRecording();
         else startRecording(c.has(0) ? c.word(0) : "stuntman_recording.mp4");
       }});
  add({"speed", {{"factor", ArgType::Number}}, "simulated seconds per wall second (0.01..20)", "",
       [this](World&, const Command& c) {
         const double s = c.number(0);
         if (!(s >= 0.01 && s <= 20)) throw CommandError("speed: expected 0.01..20, found " + c.word(0));
         playback_->speed = s;
       }});
  add({"reset", {}, "back to the state at load", "", [this](World&, const Command&) { playback_->reset(); }});
  add({"rewind", {{"seconds", ArgType::Number}}, "go back SECONDS through the snapshot ring", "",
       [this](World&, const Command& c) { playback_->rewindBy(c.number(0)); }});
  add({"follow", {{"on_off", ArgType::Word, true}}, "camera follows the character (on/off)", "",
       [this](World&, const Command& c) { follow_ = c.has(0) ? c.word(0) != "off" : !follow_; }});
  add({"camera", {{"yaw", ArgType::Number}, {"pitch", ArgType::Number}, {"distance", ArgType::Number, true}},
       "orbit the camera to YAW PITCH degrees (and DISTANCE m) around its target", "",
       [this](World&, const Command& c) {
         constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
         camera_.yaw = c.number(0) * kRadPerDeg;
         camera_.pitch = std::clamp(c.number(1) * kRadPerDeg, -1.5, 1.5);
         if (c.has(2)) {
           if (!(c.number(2) > 0.2 && c.number(2) < 100)) throw CommandError("camera: DISTANCE must be in (0.2, 100) m");
           camera_.distance = c.number(2);
         }
       }});
  add({"ui", {{"on_off", ArgType::Word, true}}, "show or hide the panels", "",
       [this](World&, const Command& c) { opt_.ui = c.has(0) ? c.word(0) != "off" : !opt_.ui; }});
  add({"quit", {}, "close the viewer", "", [this](World&, const Command&) { quit_ = true; }});
}

// Plot samples, every kPlotInterval of simulated time.
void Viewer::sample() {
  if (world_->time() + 1e-12 < nextPlot_) return;
  nextPlot_ = world_->time() + kPlotInterval;
  const render::SceneOverlay ov = render::computeOverlay(*world_);
  if (const auto* ch = firstCharacter(ov)) {
    comHeight_.add(float(ch->com.y()));
    comSpeed_.add(float(ch->comVelocity.norm()));
  }
  contactForce_.add(float(ov.totalContactForce));
}

void Viewer::frameInput(double dt) {
  ImGuiIO& io = ImGui::GetIO();
  int ww = 0, wh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  const render::Ray ray = camera_.rayThrough(io.MousePos.x, io.MousePos.y, ww, wh);
  const bool mouseFree = !io.WantCaptureMouse;

  // Hover: the body under the cursor, tinted (not while dragging the camera).
  hover_.reset();
  if (mouseFree && !orbiting_ && !panning_ && !drag_) hover_ = render::pickBody(*world_, ray, pickMeshes_);

  const bool shift = io.KeyShift;
  if (mouseFree && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (!shift && hover_) {
      PushDrag d;
      d.hit = *hover_;
      d.grabbedWorld = hover_->point;
      d.cursorWorld = hover_->point;
      d.planeDistance = (hover_->point - camera_.eye()).dot((camera_.target - camera_.eye()).normalized());
      drag_ = d;
      if (!world_->commands().find("push") && !warnedNoPush_) {
        console_->print("mouse push: this scene has no `push` verb (add an actuator of type push)",
                        Console::Line::Kind::Error);
        warnedNoPush_ = true;
      }
    } else if (shift) {
      panning_ = true;
    } else {
      orbiting_ = true;
    }
  }
  if (mouseFree && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ImGui::IsMouseClicked(ImGuiMouseButton_Middle)))
    panning_ = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    orbiting_ = false;
    drag_.reset();
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
      !ImGui::IsMouseDown(ImGuiMouseButton_Middle))
    panning_ = false;
  if (orbiting_) camera_.orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (panning_) {
    camera_.pan(io.MouseDelta.x, io.MouseDelta.y, wh);
    follow_ = false;
  }
  if (drag_) drag_->cursorWorld = pointOnDragPlane(camera_, ray, drag_->planeDistance);
  if (mouseFree && io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);

  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(GLFW_KEY_SPACE)) world_->paused = !world_->paused;
    if (ImGui::IsKeyPressed(GLFW_KEY_N)) console_->submit("step 1", false);
    if (ImGui::IsKeyPressed(GLFW_KEY_B)) console_->submit("throw head 8");
    if (ImGui::IsKeyPressed(GLFW_KEY_R)) playback_->reset();
    if (ImGui::IsKeyPressed(GLFW_KEY_F)) follow_ = !follow_;
    if (ImGui::IsKeyPressed(GLFW_KEY_C)) renderOptions_.collisionShapes = !renderOptions_.collisionShapes;
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) quit_ = true;
  }
  if (follow_)
    if (const auto focus = render::characterFocus(*world_)) camera_.follow(*focus, dt);
}

// While dragging: renew a short push toward the cursor, only as simulated time passes.
void Viewer::updatePush() {
  if (!drag_) return;
  const System* sys = drag_->hit.system;
  const size_t b = size_t(drag_->hit.body);
  if (b >= sys->bodies.size()) return;
  drag_->grabbedWorld = sys->bodies[b].toWorld(drag_->hit.pointInBody);
  if (!world_->commands().find("push") || world_->paused) return;
  if (world_->time() + 1e-12 < drag_->nextPushTime) return;
  const PushSettings settings;
  const Vec3 f = pushForce(drag_->grabbedWorld, drag_->cursorWorld, settings);
  if (f.norm() < 1.0) return;
  const std::string line = pushCommand(sys->name(), sys->model()->bodies[b].name, f, settings.pulse, drag_->hit.pointInBody);
  if (!console_->submit(line, false)) drag_.reset();
  else drag_->nextPushTime = world_->time() + settings.pulse;
}

void Viewer::startRecording(const std::string& path) {
  try {
    video_ = std::make_unique<capture::VideoEncoder>(path, fbWidth_, fbHeight_, 30.0);
    console_->print("recording " + path + " (" + std::to_string(fbWidth_) + "x" + std::to_string(fbHeight_) + ")");
  } catch (const std::exception& e) {
    console_->print(std::string("record: ") + e.what(), Console::Line::Kind::Error);
  }
}

void Viewer::stopRecording() {
  if (!video_) return;
  try {
    video_->finish();
    console_->print("wrote " + video_->path() + " (" + std::to_string(video_->frames()) + " frames)");
  } catch (const std::exception& e) {
    console_->print(std::string("record: ") + e.what(), Console::Line::Kind::Error);
  }
  video_.reset();
}

void Viewer::writeScreenshot(const std::string& path) {
  try {
    render::writePng(path, renderer_->readPixels(fbWidth_, fbHeight_));
    console_->print("wrote " + path);
  } catch (const std::exception& e) {
    console_->print(std::string("screenshot: ") + e.what(), Console::Line::Kind::Error);
  }
}

void Viewer::playbackPanel() {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Playback");
  ImGui::Text("t = %.3f s   step %llu", world_->time(), static_cast<unsigned long long>(world_->stepCount()));
  if (ImGui::Button(world_->paused ? "Play" : "Pause")) world_->paused = !world_->paused;
  ImGui::SameLine();
  if (ImGui::Button("Step")) console_->submit("step 1", false);
  ImGui::SameLine();
  if (ImGui::Button("Step 0.1 s")) {
    world_->paused = true;
    playback_->step(std::max(1, int(std::lround(0.1 / world_->settings().timestep))));
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) playback_->reset();
  float speed = float(playback_->speed);
  if (ImGui::SliderFloat("speed", &speed, 0.02f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) playback_->speed = speed;
  if (ImGui::Button("0.1x")) playback_->speed = 0.1;
  ImGui::SameLine();
  if (ImGui::Button("0.25x")) playback_->speed = 0.25;
  ImGui::SameLine();
  if (ImGui::Button("1x")) playback_->speed = 1.0;
  ImGui::SameLine();
  if (ImGui::Button("4x")) playback_->speed = 4.0;
  // Rewind: pick a snapshot of the ring.
  const int count = int(playback_->snapshotCount());
  int index = count - 1;
  if (count > 1 && ImGui::SliderInt("rewind", &index, 0, count - 1, "")) {
    world_->paused = true;
    playback_->rewindTo(size_t(index));
  }
  if (count > 1) {
    ImGui::SameLine();
    ImGui::TextDisabled("%.1f s kept", playback_->snapshotTime(size_t(count - 1)) - playback_->snapshotTime(0));
  }
  ImGui::Separator();
  ImGui::Checkbox("follow (F)", &follow_);
  ImGui::SameLine();
  if (ImGui::Button("frame character")) {
    camera_ = render::defaultCamera(*world_);
    follow_ = true;
  }
  ImGui::Checkbox("shadows", &renderOptions_.shadows);
  ImGui::SameLine();
  ImGui::Checkbox("grid", &renderOptions_.grid);
  ImGui::SameLine();
  ImGui::Checkbox("collision (C)", &renderOptions_.collisionShapes);
  ImGui::Checkbox("support polygon", &renderOptions_.supportPolygon);
  ImGui::SameLine();
  ImGui::Checkbox("COM", &renderOptions_.centerOfMass);
  ImGui::Checkbox("contact forces", &renderOptions_.contactForces);
  ImGui::SameLine();
  ImGui::Checkbox("pelvis axes", &renderOptions_.pelvisAxes);
  ImGui::Checkbox("joints at limits", &renderOptions_.jointLimits);
  ImGui::Separator();
  if (ImGui::Button("Screenshot")) {
    static int n = 0;
    screenshotRequest_ = "stuntman_screenshot_" + std::to_string(n++) + ".png";
  }
  ImGui::SameLine();
  if (ImGui::Button(video_ ? "Stop recording" : "Record video")) {
    if (video_) stopRecording();
    else startRecording("stuntman_recording.mp4");
  }
  ImGui::SameLine();
  if (ImGui::Button("Throw (B)")) console_->submit("throw head 8");
  ImGui::TextDisabled("drag a body to push it; right-drag pans");
  ImGui::End();
}

int inputCallback(ImGuiInputTextCallbackData* data) {
  auto* console = static_cast<Console*>(data->UserData);
  std::string replacement;
  if (data->EventFlag == ImGuiInputTextFlags_CallbackHistory) {
    replacement = data->EventKey == ImGuiKey_UpArrow ? console->historyUp() : console->historyDown();
  } else if (data->EventFlag == ImGuiInputTextFlags_CallbackCompletion) {
    std::vector<std::string> candidates;
    replacement = console->complete(std::string(data->Buf, size_t(data->BufTextLen)), &candidates);
    if (candidates.size() > 1) {
      std::string all;
      for (const auto& c : candidates) all += c + "  ";
      console->print(all);
    }
  } else {
    return 0;
  }
  data->DeleteChars(0, data->BufTextLen);
  data->InsertChars(0, replacement.c_str());
  return 0;
}

void Viewer::consolePanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(10, display.y - 200), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(720.0f, display.x - 420), 190), ImGuiCond_FirstUseEver);
  ImGui::Begin("Console");
  const float footer = ImGui::GetFrameHeightWithSpacing();
  ImGui::BeginChild("lines", ImVec2(0, -footer), false, ImGuiWindowFlags_HorizontalScrollbar);
  for (const Console::Line& l : console_->lines()) {
    const ImVec4 color = l.kind == Console::Line::Kind::Error   ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                         : l.kind == Console::Line::Kind::Input ? ImVec4(0.6f, 0.85f, 1.0f, 1.0f)
                                                                : ImVec4(0.9f, 0.9f, 0.9f, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::TextUnformatted(l.text.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 20) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
  const ImGuiInputTextFlags flags = ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackHistory |
                                    ImGuiInputTextFlags_CallbackCompletion;
  ImGui::PushItemWidth(-1);
  if (focusInput_) {
    ImGui::SetKeyboardFocusHere();
    focusInput_ = false;
  }
  if (ImGui::InputTextWithHint("##input", "command (help, Tab completes, Up/Down history)", input_, sizeof input_, flags,
                               inputCallback, console_.get())) {
    console_->submit(input_);
    input_[0] = 0;
    focusInput_ = true;
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void Viewer::controllerPanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 390, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, 210), ImGuiCond_FirstUseEver);
  ImGui::Begin("Controllers");
  std::vector<const LogEntry*> entries;
  for (const LogEntry& e : world_->logEntries())
    if (e.category == "transition" || e.category == "bid") entries.push_back(&e);
  // The timeline: a bar over [0, now], a tick per transition (tall) or bid (short).
  const double span = std::max(1.0, world_->time());
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(50.0f, ImGui::GetContentRegionAvail().x), height = 28.0f;
  draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(45, 45, 55, 255));
  for (const LogEntry* e : entries) {
    const float x = origin.x + float(e->time / span) * width;
    const unsigned hue = unsigned(std::hash<std::string>{}(e->source)) & 0xffffffu;
    const ImU32 color = IM_COL32(120 + (hue & 0x7f), 120 + ((hue >> 8) & 0x7f), 120 + ((hue >> 16) & 0x7f), 255);
    const bool transition = e->category == "transition";
    draw->AddLine(ImVec2(x, origin.y + (transition ? 0.0f : height * 0.5f)), ImVec2(x, origin.y + height), color,
                  transition ? 2.0f : 1.0f);
  }
  const float now = origin.x + float(world_->time() / span) * width;
  draw->AddLine(ImVec2(now, origin.y), ImVec2(now, origin.y + height), IM_COL32(255, 80, 80, 255), 1.0f);
  ImGui::Dummy(ImVec2(width, height));
  if (entries.empty()) ImGui::TextDisabled("no transitions or bids in the log yet");
  ImGui::BeginChild("entries");
  const size_t first = entries.size() > 300 ? entries.size() - 300 : 0;
  for (size_t i = first; i < entries.size(); ++i) {
    const LogEntry& e = *entries[i];
    ImGui::Text("%8.3f  %-10s %s: %s", e.time, e.category.c_str(), e.source.c_str(), e.text.c_str());
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 20) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
  ImGui::End();
}

void Viewer::plotsPanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 390, 230), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, 250), ImGuiCond_FirstUseEver);
  ImGui::Begin("Plots");
  auto plot = [](const char* label, const PlotRing& r, const char* unit) {
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%.3f %s", double(r.latest()), unit);
    // Oldest first: the ring starts at `next` once full.
    const int count = int(r.filled);
    const int offset = r.filled < r.values.size() ? 0 : int(r.next);
    ImGui::PlotLines(label, r.values.data(), count, offset, overlay, FLT_MAX, FLT_MAX, ImVec2(0, 55));
  };
  plot("COM height", comHeight_, "m");
  plot("COM speed", comSpeed_, "m/s");
  plot("contact force", contactForce_, "N");
  ImGui::TextDisabled("last %.0f s of simulated time", kPlotSamples * kPlotInterval);
  ImGui::End();
}

void Viewer::parametersPanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 390, 490), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, std::max(120.0f, display.y - 500)), ImGuiCond_FirstUseEver);
  ImGui::Begin("Parameters");
  auto show = [&](const Object& o) {
    const std::string title = o.name() + " (" + kindName(o.kind()) + " " + o.typeName() + ")";
    if (!ImGui::TreeNode(title.c_str())) return;
    for (const ParamDecl& d : o.params().decls()) {
      const std::string key = o.name() + "." + d.name;
      if (!o.params().has(d.name)) continue;
      YAML::Emitter em;
      em << YAML::Flow << o.params().node(d.name);
      const std::string current = em.c_str();
      ImGui::PushID(key.c_str());
      if (d.type == STUNTMAN_PARAM_BOOL) {
        bool v = current == "true";
        if (ImGui::Checkbox(d.name, &v)) console_->submit("set " + key + (v ? " true" : " false"));
      } else {
        auto it = paramEdits_.find(key);
        if (it == paramEdits_.end()) it = paramEdits_.emplace(key, current).first;
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s", it->second.c_str());
        ImGui::SetNextItemWidth(160);
        if (ImGui::InputText(d.name, buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) {
          if (!console_->submit("set " + key + " " + buf)) it->second = current;
          else it->second = buf;
        } else if (!ImGui::IsItemActive()) {
          it->second = current;
        } else {
          it->second = buf;
        }
      }
      if (ImGui::IsItemHovered() && d.help) ImGui::SetTooltip("%s%s%s", d.help, d.units && *d.units ? "  units: " : "",
                                                             d.units ? d.units : "");
      ImGui::PopID();
    }
    ImGui::TreePop();
  };
  for (const auto& o : world_->systems()) show(*o);
  for (const auto& o : world_->simulators()) show(*o);
  for (const auto& o : world_->actuators()) show(*o);
  for (const auto& o : world_->geometries()) show(*o);
  ImGui::End();
}

void Viewer::drawUi() {
  playbackPanel();
  consolePanel();
  controllerPanel();
  plotsPanel();
  parametersPanel();
}

int Viewer::run() {
  load();
  for (const auto& c : opt_.commands) pending_.push_back(c);

  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "viewer: GLFW error %d: %s\n", code, text); });
  if (!glfwInit()) throw Error("viewer: cannot initialise GLFW (is there a display? try xvfb-run -a)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  const std::string title = "Stuntman - " + (opt_.model.empty() ? opt_.scene : opt_.model);
  window_ = glfwCreateWindow(opt_.width, opt_.height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("viewer: cannot open an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  renderer_ = std::make_unique<render::Renderer>(&glfwProc);
  console_->print("viewer: " + renderer_->glVersion() + "; type help");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working folder
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.94f;
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330");

  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window_) && !quit_) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::clamp(std::chrono::duration<double>(now - last).count(), 0.0, 0.1);
    last = now;
    glfwGetFramebufferSize(window_, &fbWidth_, &fbHeight_);

    // A scripted command per frame, as if typed, before the world advances.
    if (!pending_.empty()) {
      console_->submit(pending_.front());
      pending_.pop_front();
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    frameInput(dt);
    playback_->advance(dt);
    updatePush();

    std::vector<render::OverlayLine> lines;
    if (drag_) lines.push_back({drag_->grabbedWorld, drag_->cursorWorld, {1.0f, 0.85f, 0.1f, 1.0f}, 0.01, true});
    renderOptions_.extraLines = lines;
    renderOptions_.highlightSystem = drag_ ? drag_->hit.system : hover_ ? hover_->system : nullptr;
    renderOptions_.highlightBody = drag_ ? drag_->hit.body : hover_ ? hover_->body : -1;
    renderer_->render(*world_, camera_, fbWidth_, fbHeight_, renderOptions_);
    if (opt_.ui) drawUi();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (video_) {
      try {
        video_->addFrame(renderer_->readPixels(fbWidth_, fbHeight_));
      } catch (const std::exception& e) {
        console_->print(std::string("record: ") + e.what(), Console::Line::Kind::Error);
        video_.reset();
      }
    }
    if (!screenshotRequest_.empty()) {
      writeScreenshot(screenshotRequest_);
      screenshotRequest_.clear();
    }
    ++frames_;
    if (pending_.empty()) ++framesAfterScript_;
    if (opt_.exitAfterFrames >= 0 && framesAfterScript_ >= opt_.exitAfterFrames) quit_ = true;
    if (quit_ && !opt_.screenshot.empty()) writeScreenshot(opt_.screenshot);
    glfwSwapBuffers(window_);
  }
  stopRecording();
  std::printf("viewer: closed at t = %.6f s after %ld frames\n", world_->time(), frames_);

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  renderer_.reset();  // needs its context current
  glfwDestroyWindow(window_);
  glfwTerminate();
  world_->commands().remove("viewer");
  world_->onLog = nullptr;
  console_.reset();
  playback_.reset();
  world_.reset();
  return 0;
}

std::vector<std::string> splitCommands(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ';' || c == '\n') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  // Drop blanks and # comments.
  std::vector<std::string> kept;
  for (auto& s : out) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos || s[a] == '#') continue;
    kept.push_back(s.substr(a));
  }
  return kept;
}

}  // namespace

const char* viewUsage() { return kUsage; }

int viewCommand(const std::vector<std::string>& args) {
  ViewerOptions o;
  try {
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> const std::string& {
        if (i + 1 >= args.size()) throw Error("option " + a + " needs a value");
        return args[++i];
      };
      if (a == "--model") o.model = value();
      else if (a == "--commands") {
        for (auto& c : splitCommands(value())) o.commands.push_back(c);
      } else if (a == "--script") {
        const std::string file = value();
        std::ifstream in(file);
        if (!in) throw Error("--script " + file + ": cannot read the file");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        for (auto& c : splitCommands(text)) o.commands.push_back(c);
      } else if (a == "--screenshot") o.screenshot = value();
      else if (a == "--exit-after-frames") o.exitAfterFrames = std::stol(value());
      else if (a == "--size") {
        const std::string v = value();
        if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 64)
          throw Error("--size: expected WxH such as 1280x720, found '" + v + "'");
      } else if (a == "--speed") o.speed = std::stod(value());
      else if (a == "--paused") o.paused = true;
      else if (a == "--no-ui") o.ui = false;
      else if (a == "--help" || a == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
      } else if (a.rfind("--", 0) == 0) throw Error("unknown option '" + a + "'");
      else if (o.scene.empty()) o.scene = a;
      else throw Error("one scene only; found '" + o.scene + "' and '" + a + "'");
    }
    if (o.scene.empty() == o.model.empty()) throw Error("give a SCENE or --model FILE");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stuntman view: %s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    Viewer v(std::move(o));
    return v.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stuntman view: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace stuntman::viewer
