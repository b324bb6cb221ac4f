#include "io/frame_output.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "io/atomic_output.h"
#include "io/frame_queue.h"
#include "io/temporary_files.h"
#include "io/video_writer.h"
#include "model/error.h"

namespace gyrophase {
namespace fs = std::filesystem;

FrameOutputKind FrameOutputKindOf(const std::string& target) {
  const fs::path path(target);
  if (target == "-")
    throw InputError(
        "-o -: an animation cannot go to standard output; allowed: OUT.mp4 (H.264), OUT.gif, "
        "or a directory (a trailing / or no extension; ./- names a directory '-') for PNG "
        "frames");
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
    target_ = ResolvedOutputPath(t.string());  // a symbolic link: the folder it names
    const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(parent, ec) || access(parent.c_str(), W_OK) != 0)
      throw InputError("-o " + target + ": directory '" + parent.string() +
                       "' does not exist or is not writable");
    if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
      throw InputError("-o " + target + ": exists and is not a directory");
    SweepStaleTemporaries(parent, target_.filename().string());
    SweepStaleTemporaries(parent, target_.filename().string() + ".old");  // see Commit
    temporary_ = parent / TemporaryName(target_.filename().string());
    fs::remove_all(temporary_, ec);
    live_.Track(temporary_, true);
    if (!fs::create_directory(temporary_, ec) || ec)
      throw InputError("-o " + target + ": cannot create the directory " + temporary_.string() +
                       ": " + ec.message());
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
    std::ostringstream list;
    list << "# gyrophase animation: PNG frames for LaTeX's animate package\n"
         << "fps = " << fps_ << "\nframes = " << count_ << "\nwidth = " << width_
         << "\nheight = " << height_ << "\nfirst = frame_00000.png\n"
         << "latex = \\animategraphics[autoplay,loop,width=\\linewidth]{" << fps_ << "}{"
         << target_.filename().string() << "/frame_}{00000}{";
    char last[16];
    std::snprintf(last, sizeof last, "%05d", count_ - 1);
    list << last << "}\n";
    WriteFileAtomically((temporary_ / "frames.txt").string(), list.str());
    std::error_code ec;
    fs::path old;
    if (fs::exists(target_, ec)) {
      old = target_.parent_path() / TemporaryName(target_.filename().string() + ".old");
      fs::rename(target_, old, ec);
      if (ec) throw InputError("-o " + target_.string() + ": cannot replace it: " + ec.message());
    }
    fs::rename(temporary_, target_, ec);
    if (ec) {
      std::error_code ignored;
      if (!old.empty()) fs::rename(old, target_, ignored);  // the old frames back in place
      throw InputError("-o " + target_.string() + ": cannot rename " + temporary_.string() +
                       " into place: " + ec.message());
    }
    committed_ = true;
    live_.Forget();
    if (!old.empty()) fs::remove_all(old, ec);
  }

 private:
  fs::path target_, temporary_;
  int fps_;
  std::vector<io::PngText> text_;
  int width_ = 0, height_ = 0, count_ = 0;
  bool committed_ = false;
  LiveTemporary live_;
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
    // The provenance as the MP4's comment: the text chunks' "key: value" lines.
    std::string comment;
    for (const io::PngText& t : text) comment += t.key + ": " + t.value + "\n";
    impl_->video.emplace(
        target, VideoOptions{kind == FrameOutputKind::kGif ? VideoFormat::kGif : VideoFormat::kMp4,
                             width, height, fps, 18, comment});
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
