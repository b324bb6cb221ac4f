#include "io/frame_output.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "io/frame_queue.h"
#include "io/video_writer.h"
#include "model/error.h"

namespace gyrophase {
namespace fs = std::filesystem;

FrameOutputKind FrameOutputKindOf(const std::string& target) {
  const fs::path path(target);
  if (!target.empty() && target.back() == '/') return FrameOutputKind::kDirectory;
  const std::string ext = path.extension().string();
  if (ext.empty()) return FrameOutputKind::kDirectory;
  if (ext == ".mp4") return FrameOutputKind::kMp4;
  if (ext == ".gif") return FrameOutputKind::kGif;
  throw InputError("-o " + target + ": unknown extension '" + ext +
                   "'; allowed: .mp4 (H.264), .gif, or a directory (a trailing / or no extension) "
                   "for PNG frames");
}

namespace {

constexpr size_t kQueueCapacity = 4;

// PNG frames into a temporary directory, renamed over the target when complete.
class FrameDirectory {
 public:
  FrameDirectory(const std::string& target, int fps, std::vector<io::PngText> text)
      : fps_(fps), text_(std::move(text)) {
    fs::path t(target);
    if (t.filename().empty()) t = t.parent_path();
    target_ = t;
    const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(parent, ec) || access(parent.c_str(), W_OK) != 0)
      throw InputError("-o " + target + ": directory '" + parent.string() +
                       "' does not exist or is not writable");
    if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
      throw InputError("-o " + target + ": exists and is not a directory");
    temporary_ = parent / ("." + target_.filename().string() + ".tmp-" + std::to_string(getpid()));
    fs::remove_all(temporary_, ec);
    fs::create_directory(temporary_);
  }
  ~FrameDirectory() {
    std::error_code ec;
    if (!committed_) fs::remove_all(temporary_, ec);
  }

  void Write(const figure::Image& frame, int index) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", index);
    io::WritePng((temporary_ / name).string(), frame, text_);
    width_ = frame.width, height_ = frame.height, count_ = index + 1;
  }

  void Commit() {
    std::ofstream list(temporary_ / "frames.txt");
    list << "# gyrophase animation: PNG frames for LaTeX's animate package\n"
         << "fps = " << fps_ << "\nframes = " << count_ << "\nwidth = " << width_
         << "\nheight = " << height_ << "\nfirst = frame_00000.png\n"
         << "latex = \\animategraphics[autoplay,loop,width=\\linewidth]{" << fps_
         << "}{frame_}{00000}{";
    char last[16];
    std::snprintf(last, sizeof last, "%05d", count_ - 1);
    list << last << "}\n";
    list.close();
    if (!list) throw InputError("cannot write " + (temporary_ / "frames.txt").string());
    std::error_code ec;
    fs::path old;
    if (fs::exists(target_, ec)) {
      old = target_.string() + ".old-" + std::to_string(getpid());
      fs::rename(target_, old);
    }
    fs::rename(temporary_, target_);
    committed_ = true;
    if (!old.empty()) fs::remove_all(old, ec);
  }

 private:
  fs::path target_, temporary_;
  int fps_;
  std::vector<io::PngText> text_;
  int width_ = 0, height_ = 0, count_ = 0;
  bool committed_ = false;
};

}  // namespace

struct FrameOutput::Impl {
  std::optional<VideoWriter> video;
  std::optional<FrameDirectory> directory;
  std::optional<FrameQueue<std::pair<figure::Image, int>>> png_queue;
  int next = 0;
};

FrameOutput::FrameOutput(const std::string& target, int width, int height, int fps,
                         std::vector<io::PngText> text)
    : impl_(std::make_unique<Impl>()) {
  const FrameOutputKind kind = FrameOutputKindOf(target);
  if (kind == FrameOutputKind::kDirectory) {
    if (fps <= 0) throw InputError("--fps " + std::to_string(fps) + ": allowed: fps > 0");
    impl_->directory.emplace(target, fps, std::move(text));
    impl_->png_queue.emplace(
        [this](std::pair<figure::Image, int>& item) {
          impl_->directory->Write(item.first, item.second);
        },
        kQueueCapacity);
  } else {
    impl_->video.emplace(
        target, VideoOptions{kind == FrameOutputKind::kGif ? VideoFormat::kGif : VideoFormat::kMp4,
                             width, height, fps, 18});
  }
}

FrameOutput::~FrameOutput() = default;

void FrameOutput::Add(figure::Image frame) {
  if (impl_->video)
    impl_->video->AddFrame(std::move(frame));
  else
    impl_->png_queue->Push({std::move(frame), impl_->next});
  ++impl_->next;
}

void FrameOutput::Finish() {
  if (impl_->video) {
    impl_->video->Finish();
    return;
  }
  impl_->png_queue->Close();
  impl_->directory->Commit();
}

double FrameOutput::EncodeSeconds() const {
  return impl_->video ? impl_->video->EncodeSeconds() : impl_->png_queue->BusySeconds();
}

}  // namespace gyrophase
