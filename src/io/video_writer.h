#pragma once
// Encodes RGBA frames into a video file with FFmpeg's libraries:
//   .mp4  H.264 (libx264, yuv420p, CRF quality) in MP4, playable by browsers and common players
//   .gif  palette-optimised GIF: libavfilter's palettegen (one palette for the whole clip,
//         stats over every frame) and paletteuse (Floyd–Steinberg-free "sierra2_4a" dither)
// Frames are encoded on a worker thread fed through a bounded queue, so that the caller's
// rendering and the encoding overlap; AddFrame blocks only when the queue is full.
// The file appears only when Finish() succeeds (written beside the target, then renamed);
// a writer destroyed before that leaves nothing behind. Output is deterministic: x264 runs
// single-threaded and every muxer/encoder gets the bitexact flags (no version strings).

#include <memory>
#include <string>

#include "figure/image.h"

namespace gyrophase {

enum class VideoFormat { kMp4, kGif };

struct VideoOptions {
  VideoFormat format = VideoFormat::kMp4;
  int width = 0;  // pixels; MP4 needs even dimensions (yuv420p)
  int height = 0;
  int fps = 30;  // frames per second, > 0
  int crf = 18;  // H.264 constant rate factor (0 lossless .. 51); 18 is visually lossless
  // The provenance (as the PNG frames' text chunks): the MP4 container's "comment" metadata,
  // a GIF's Comment Extension before its trailer; empty: none.
  std::string comment;
};

class VideoWriter {
 public:
  // Throws InputError for options out of range (odd MP4 size, fps <= 0) or an unwritable
  // target; std::runtime_error when FFmpeg lacks the encoder.
  VideoWriter(const std::string& target, const VideoOptions& options);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues one frame (width × height, RGBA, top row first). Rethrows an encoder failure.
  void AddFrame(figure::Image frame);
  // Flushes the encoder, writes the trailer and renames the file into place.
  void Finish();

  int FramesAdded() const;
  // Seconds the worker thread spent encoding so far (complete after Finish).
  double EncodeSeconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrophase
