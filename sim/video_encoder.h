// Hands RGB frames to ffmpeg (Debian's package, run as a program), which writes them to a file
// in the format its extension names: an H.264 .mp4 for videos, a .png for a single picture.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace terrapod::sim {

class VideoEncoder {
 public:
  // Starts ffmpeg. Throws InputError if the file cannot be written or ffmpeg is not installed.
  VideoEncoder(const std::string& path, int width, int height, int fps);
  // Waits for ffmpeg if Finish was not called; never throws.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame, width x height x 3 bytes, top row first. Throws std::runtime_error if ffmpeg
  // stopped taking frames.
  void Write(const std::vector<unsigned char>& rgb);
  // Closes the stream and waits for ffmpeg; throws std::runtime_error if it failed.
  void Finish();

  int frames() const { return frames_; }

 private:
  std::string path_;
  std::size_t frame_bytes_;
  int pipe_ = -1;
  pid_t pid_ = -1;
  int frames_ = 0;
};

// Writes one RGB picture (top row first) as a PNG through ffmpeg.
void WritePng(const std::string& path, int width, int height,
              const std::vector<unsigned char>& rgb);

// Throws InputError if `path` cannot be written (it is created, empty).
void CheckWritable(const std::string& path);

// True if `program` is found on PATH.
bool OnPath(const std::string& program);

}  // namespace terrapod::sim
