#include "render/output/VideoWriter.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace velos::render {

namespace {

class Mp4Sink final : public FrameSink {
 public:
  // The video is written under a partial name and renamed when whole: a capture that fails
  // half-way leaves no file that looks finished (and an earlier video stays until then).
  Mp4Sink(const std::filesystem::path& file, int width, int height, double fps, int crf, const std::string& preset)
      : file_(file), partial_(file.string() + ".partial"), width_(width), height_(height) {
    if (width % 2 || height % 2) throw std::invalid_argument("an MP4 (yuv420p) needs an even width and height, not " +
                                                             std::to_string(width) + "x" + std::to_string(height));
    // A dead encoder must show as a failed write, not kill us with SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    int fds[2];
    // Close-on-exec: ffmpeg inherits its stdin and nothing else of ours (DDS sockets, files).
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot make a pipe to ffmpeg: ") + std::strerror(errno));
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", fps);
    const std::string crf_s = std::to_string(crf);
    std::vector<std::string> args = {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                     "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-framerate", rate, "-i", "-",
                                     "-c:v", "libx264", "-preset", preset, "-crf", crf_s, "-pix_fmt", "yuv420p",
                                     "-movflags", "+faststart", "-f", "mp4", partial_.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    const int rc = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close_fd(fds[0]);
    if (rc != 0) {
      close_fd(fds[1]);
      throw std::runtime_error(std::string("cannot start ffmpeg (Debian package ffmpeg): ") + std::strerror(rc));
    }
    fd_ = fds[1];
  }

  ~Mp4Sink() override {
    if (fd_ >= 0) {  // not closed: the capture failed; the encoder's output is not a whole video
      close_fd(fd_);
      fd_ = -1;
    }
    if (pid_ > 0) wait_encoder();
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
  }

  void write(const Image& f) override {
    if (fd_ < 0) throw std::runtime_error("the video " + file_.string() + " is closed");
    if (f.width != width_ || f.height != height_) throw std::invalid_argument("a frame of another size than the video's");
    const std::uint8_t* p = f.rgb.data();
    std::size_t left = f.rgb.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        close_fd(fd_);
        fd_ = -1;
        wait_encoder();
        throw std::runtime_error("ffmpeg stopped taking frames for " + file_.string() + " (see its message above)");
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    ++frames_;
  }

  void close() override {
    if (fd_ >= 0) {
      close_fd(fd_);
      fd_ = -1;
    }
    if (pid_ > 0) {
      const int status = wait_encoder();
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("ffmpeg failed writing " + file_.string() + " (status " + std::to_string(status) + ")");
      std::error_code ec;
      std::filesystem::rename(partial_, file_, ec);
      if (ec) throw std::runtime_error("cannot rename " + partial_.string() + " to " + file_.string() + ": " + ec.message());
    }
  }

  [[nodiscard]] std::uint64_t frames() const override { return frames_; }

 private:
  static void close_fd(int fd) { ::close(fd); }
  int wait_encoder() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }

  std::filesystem::path file_, partial_;
  int width_, height_;
  pid_t pid_{-1};
  int fd_{-1};
  std::uint64_t frames_{0};
};

class PngSink final : public FrameSink {
 public:
  explicit PngSink(std::filesystem::path folder) : folder_(std::move(folder)) {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec || !std::filesystem::is_directory(folder_)) throw std::runtime_error("cannot make the folder " + folder_.string());
  }
  void write(const Image& f) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06llu.png", static_cast<unsigned long long>(frames_ + 1));
    write_png(f, folder_ / name);
    ++frames_;
  }
  void close() override {}
  [[nodiscard]] std::uint64_t frames() const override { return frames_; }

 private:
  std::filesystem::path folder_;
  std::uint64_t frames_{0};
};

}  // namespace

std::unique_ptr<FrameSink> open_mp4(const std::filesystem::path& file, int width, int height, double fps, int crf,
                                    const std::string& preset) {
  return std::make_unique<Mp4Sink>(file, width, height, fps, crf, preset);
}

std::unique_ptr<FrameSink> open_png_sequence(const std::filesystem::path& folder) { return std::make_unique<PngSink>(folder); }

}  // namespace velos::render
