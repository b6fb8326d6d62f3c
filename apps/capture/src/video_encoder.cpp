#include "stuntman/capture/video_encoder.hpp"

#include "stuntman/capture/atomic_file.hpp"
#include "stuntman/error.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace stuntman::capture {

namespace {

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string extensionOf(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

std::string VideoEncoder::findFfmpeg() {
  if (const char* env = std::getenv("STUNTMAN_FFMPEG"); env && *env) return access(env, X_OK) == 0 ? env : "";
  const char* pathEnv = std::getenv("PATH");
  std::stringstream dirs(pathEnv ? pathEnv : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : path_(path), temporary_(temporaryPath(path)), width_(width), height_(height) {
  const std::string ffmpeg = findFfmpeg();
  if (ffmpeg.empty())
    throw Error(path + ": ffmpeg is not installed (apt-get install ffmpeg, or set STUNTMAN_FFMPEG); no video");
  const std::string ext = extensionOf(path);
  const char* format = ext == ".mp4" ? "mp4" : ext == ".mov" ? "mov" : ext == ".mkv" ? "matroska" : nullptr;
  if (!format) throw Error(path + ": unknown video extension '" + ext + "' (use .mp4, .mov or .mkv)");
  // Raw RGBA in; H.264 yuv420p out (even sizes, padded), playable everywhere.
  std::ostringstream cmd;
  cmd << shellQuote(ffmpeg) << " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " << width << "x"
      << height << " -r " << fps << " -i - -an -vf " << shellQuote("pad=ceil(iw/2)*2:ceil(ih/2)*2")
      << " -c:v libx264 -pix_fmt yuv420p"
      << " -crf 20 -f " << format << " " << shellQuote(temporary_);
  // A dead ffmpeg must fail a write, not kill this process with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) throw Error(path + ": cannot start ffmpeg (" + ffmpeg + ")");
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) {
    pclose(pipe_);
    std::remove(temporary_.c_str());
  }
}

void VideoEncoder::addFrame(const render::Image& frame) {
  if (!pipe_) throw Error(path_ + ": the video is already finished");
  if (frame.width != width_ || frame.height != height_) throw Error(path_ + ": frame size changed mid-video");
  if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size())
    throw Error(path_ + ": ffmpeg stopped reading frames (see its message above)");
  ++frames_;
}

void VideoEncoder::finish() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(temporary_.c_str());
    throw Error(path_ + ": ffmpeg failed (exit status " +
                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  commitFile(temporary_, path_);
}

}  // namespace stuntman::capture
