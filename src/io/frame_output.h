#pragma once
// Where the frames of an animation go, chosen by the target's name:
//   OUT.mp4  H.264 video, OUT.gif  palette GIF (io/video_writer.h)
//   OUT/ or a name without extension: a directory of PNG frames frame_00000.png … for LaTeX's
//        animate package, with frames.txt listing the frame rate, the count, the size and the
//        \animategraphics line (frames named OUT/frame_: it works from the folder holding OUT/,
//        where the LaTeX document is). The frames are written into a temporary directory beside the
//        target, renamed into place when complete (replacing an older directory of frames);
//        every file is written atomically and checked, and an interrupted or failed run
//        removes the temporary directory (io/temporary_files.h).
// "-" (standard output) is an InputError naming the allowed forms. Any other extension is an InputError naming it and the allowed forms. Encoding runs on a
// worker thread (io/frame_queue.h), overlapping the caller's rendering.

#include <memory>
#include <string>
#include <vector>

#include "figure/image.h"
#include "io/png.h"

namespace gyrophase {

enum class FrameOutputKind { kMp4, kGif, kDirectory };

// Throws InputError for an unknown extension.
FrameOutputKind FrameOutputKindOf(const std::string& target);

class FrameOutput {
 public:
  // Checks the target (writable directory, known kind, even size for MP4) before any frame.
  FrameOutput(const std::string& target, int width, int height, int fps,
              std::vector<io::PngText> text);
  ~FrameOutput();
  FrameOutput(const FrameOutput&) = delete;
  FrameOutput& operator=(const FrameOutput&) = delete;

  void Add(figure::Image frame);
  void Finish();
  double EncodeSeconds() const;  // worker time spent encoding (complete after Finish)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrophase
