#pragma once
/// Where frames go: an H.264 MP4 through the ffmpeg program, or numbered PNGs in a folder.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "render/output/Image.hpp"

namespace velos::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Appends a frame (every frame has the sink's size). Throws std::runtime_error on failure.
  virtual void write(const Image& frame) = 0;
  /// Finishes the file(s). Throws std::runtime_error if the output is not whole.
  virtual void close() = 0;
  [[nodiscard]] virtual std::uint64_t frames() const = 0;
};

/// H.264 (libx264, yuv420p, +faststart so that a browser plays it while loading) by the ffmpeg
/// binary, fed raw RGB on a pipe. The encoder runs in its own process, so it uses the second
/// core while this one renders; and Debian's ffmpeg is the encoder every user already trusts.
/// `width` and `height` must be even (yuv420p). `crf`: 0 lossless .. 51; 23 is x264's default.
std::unique_ptr<FrameSink> open_mp4(const std::filesystem::path& file, int width, int height, double fps, int crf = 23,
                                    const std::string& preset = "veryfast");

/// `folder`/frame_000001.png, frame_000002.png, ... (the folder is made if missing).
std::unique_ptr<FrameSink> open_png_sequence(const std::filesystem::path& folder);

}  // namespace velos::render
