// Video files through an ffmpeg child process fed raw RGBA frames on a pipe. ffmpeg is optional:
// findFfmpeg() says whether it is there, and the encoder refuses to start without it.
#pragma once

#include "stuntman/render/image.hpp"

#include <cstdio>
#include <string>

namespace stuntman::capture {

class VideoEncoder {
 public:
  // The ffmpeg to run: $STUNTMAN_FFMPEG if set, else `ffmpeg` found on PATH; "" if neither.
  static std::string findFfmpeg();

  // Starts ffmpeg writing H.264 in an MP4 (.mp4, .mov) or Matroska (.mkv) container to a temporary
  // name next to `path`. Throws stuntman::Error if ffmpeg is missing or the extension is unknown.
  VideoEncoder(const std::string& path, int width, int height, double fps);
  ~VideoEncoder();  // without finish(): stops ffmpeg and removes the temporary file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Every frame must have the size given at construction. Throws if ffmpeg has gone away.
  void addFrame(const render::Image& frame);
  // Waits for ffmpeg and renames the file into place. Throws with ffmpeg's exit status on failure.
  void finish();
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_, temporary_;
  int width_ = 0, height_ = 0, frames_ = 0;
  FILE* pipe_ = nullptr;
};

}  // namespace stuntman::capture
