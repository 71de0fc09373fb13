#include "sim/video_encoder.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "terrapod/io/input_error.h"

extern char** environ;

namespace terrapod::sim {
namespace {

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string file = dirs.substr(start, end - start) + "/" + program;
    if (access(file.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

void CheckWritable(const std::string& path) {
  std::ofstream probe(path, std::ios::binary);
  if (!probe) throw InputError(path + ": cannot write: " + std::strerror(errno));
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : path_(path), frame_bytes_(3 * static_cast<std::size_t>(width) * height) {
  // the file's own errors are the user's to fix: find them before rendering anything
  CheckWritable(path);
  if (!OnPath("ffmpeg")) {
    throw InputError(path + ": cannot encode: ffmpeg is not installed (apt-get install ffmpeg)");
  }
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f",     "rawvideo", "-pix_fmt",     "rgb24",     "-s",    size,
                                   "-r",     rate,       "-i",           "-"};
  if (EndsWith(path, ".png")) {
    args.insert(args.end(), {"-frames:v", "1", "-update", "1"});
  } else if (EndsWith(path, ".mp4") || EndsWith(path, ".mkv") || EndsWith(path, ".mov")) {
    // yuv420p for players that know nothing else; faststart to play while it downloads
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "23", "-pix_fmt",
                             "yuv420p", "-movflags", "+faststart"});
  }
  args.push_back(path);

  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int error = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (error != 0) {
    close(fds[1]);
    throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(error));
  }
  pipe_ = fds[1];
  // a dying ffmpeg must surface as a write error, not kill this process
  std::signal(SIGPIPE, SIG_IGN);
}

VideoEncoder::~VideoEncoder() {
  if (pipe_ >= 0) close(pipe_);
  if (pid_ > 0) waitpid(pid_, nullptr, 0);
}

void VideoEncoder::Write(const std::vector<unsigned char>& rgb) {
  if (rgb.size() != frame_bytes_) throw std::runtime_error("video frame of the wrong size");
  std::size_t done = 0;
  while (done < rgb.size()) {
    const ssize_t n = write(pipe_, rgb.data() + done, rgb.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("ffmpeg stopped taking frames for " + path_);
    done += static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::Finish() {
  close(pipe_);
  pipe_ = -1;
  int status = 0;
  const pid_t pid = std::exchange(pid_, -1);
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("ffmpeg failed to write " + path_);
  }
}

void WritePng(const std::string& path, int width, int height,
              const std::vector<unsigned char>& rgb) {
  VideoEncoder png(path, width, height, 1);
  png.Write(rgb);
  png.Finish();
}

}  // namespace terrapod::sim
