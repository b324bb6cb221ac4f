#include "io/video_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/atomic_output.h"
#include "io/ffmpeg_library.h"
#include "io/frame_queue.h"
#include "model/error.h"

namespace gyrophase {
namespace {

bool IsOutputError(int code);

// FFmpeg's status `code` of `what`: an internal error, or for an output call (given the target's
// name) a failure of the file system under it, an InputError naming the file.
void Check(int code, const char* what, const std::string& target = "") {
  if (code >= 0) return;
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  io::Ffmpeg().av_strerror(code, text, sizeof text);
  if (!target.empty() && IsOutputError(code))
    throw InputError("cannot write '" + target + "': " + text + " (FFmpeg: " + what + ")");
  throw std::runtime_error(std::string("FFmpeg: ") + what + ": " + text);
}

// The errors of the file system under the output (a full disk, a file-size limit, a quota, a
// read-only or vanished device): the user's environment, not our bug (InputError, exit 2).
bool IsOutputError(int code) {
  for (int e : {EFBIG, ENOSPC, EDQUOT, EIO, EROFS, EACCES, EPERM, EPIPE, ENXIO})
    if (code == AVERROR(e)) return true;
  return false;
}

template <typename T>
T* CheckNotNull(T* p, const char* what) {
  if (!p) throw std::runtime_error(std::string("FFmpeg: ") + what + " failed");
  return p;
}

// One encoder + muxer; lives on the worker thread.
class Encoder {
 public:
  // Writes to `path` (the atomic output's temporary); messages name `target`.
  Encoder(const std::string& path, const std::string& target, const VideoOptions& o)
      : options_(o), target_(target) {
    const bool gif = o.format == VideoFormat::kGif;
    Check(io::Ffmpeg().avformat_alloc_output_context2(&format_, nullptr, gif ? "gif" : "mp4",
                                                      path.c_str()),
          "allocating the output context");
    const AVCodec* codec = gif ? io::Ffmpeg().avcodec_find_encoder(AV_CODEC_ID_GIF)
                               : io::Ffmpeg().avcodec_find_encoder_by_name("libx264");
    if (!codec)
      throw std::runtime_error(std::string("FFmpeg has no ") + (gif ? "GIF" : "libx264") +
                               " encoder (Debian package libavcodec59 provides both)");
    codec_ = CheckNotNull(io::Ffmpeg().avcodec_alloc_context3(codec), "avcodec_alloc_context3");
    codec_->width = o.width;
    codec_->height = o.height;
    codec_->time_base = {1, o.fps};
    codec_->framerate = {o.fps, 1};
    codec_->pix_fmt = gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
    codec_->thread_count = 1;  // deterministic bitstream; the caller's thread renders meanwhile
    codec_->flags |= AV_CODEC_FLAG_BITEXACT;
    if (!gif) {
      codec_->color_range = AVCOL_RANGE_MPEG;
      codec_->colorspace = AVCOL_SPC_BT709;
      codec_->color_primaries = AVCOL_PRI_BT709;
      codec_->color_trc = AVCOL_TRC_BT709;
      io::Ffmpeg().av_opt_set(codec_->priv_data, "preset", "veryfast", 0);
      io::Ffmpeg().av_opt_set(codec_->priv_data, "crf", std::to_string(o.crf).c_str(), 0);
    }
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    Check(io::Ffmpeg().avcodec_open2(codec_, codec, nullptr), "opening the encoder");
    stream_ =
        CheckNotNull(io::Ffmpeg().avformat_new_stream(format_, nullptr), "avformat_new_stream");
    stream_->time_base = codec_->time_base;
    Check(io::Ffmpeg().avcodec_parameters_from_context(stream_->codecpar, codec_),
          "stream parameters");
    format_->flags |= AVFMT_FLAG_BITEXACT;
    Check(io::Ffmpeg().avio_open(&format_->pb, path.c_str(), AVIO_FLAG_WRITE), "opening the output",
          target_);
    AVDictionary* muxer_options = nullptr;
    if (!gif) io::Ffmpeg().av_dict_set(&muxer_options, "movflags", "+faststart", 0);
    if (!gif && !o.comment.empty())
      io::Ffmpeg().av_dict_set(&format_->metadata, "comment", o.comment.c_str(), 0);
    const int header = io::Ffmpeg().avformat_write_header(format_, &muxer_options);
    io::Ffmpeg().av_dict_free(&muxer_options);
    Check(header, "writing the header", target_);
    packet_ = CheckNotNull(io::Ffmpeg().av_packet_alloc(), "av_packet_alloc");
    input_ = AllocateFrame(AV_PIX_FMT_RGBA);
    if (gif) {
      BuildPaletteGraph();
    } else {
      yuv_ = AllocateFrame(AV_PIX_FMT_YUV420P);
      scaler_ = CheckNotNull(
          io::Ffmpeg().sws_getContext(
              o.width, o.height, AV_PIX_FMT_RGBA, o.width, o.height, AV_PIX_FMT_YUV420P,
              SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr),
          "sws_getContext");
      const int* bt709 = io::Ffmpeg().sws_getCoefficients(SWS_CS_ITU709);
      io::Ffmpeg().sws_setColorspaceDetails(scaler_, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    }
  }

  ~Encoder() {
    if (format_ && format_->pb) io::Ffmpeg().avio_closep(&format_->pb);
    io::Ffmpeg().avfilter_graph_free(&graph_);
    io::Ffmpeg().sws_freeContext(scaler_);
    io::Ffmpeg().av_frame_free(&input_);
    io::Ffmpeg().av_frame_free(&yuv_);
    io::Ffmpeg().av_packet_free(&packet_);
    io::Ffmpeg().avcodec_free_context(&codec_);
    io::Ffmpeg().avformat_free_context(format_);
  }

  void Encode(const figure::Image& image) {
    Check(io::Ffmpeg().av_frame_make_writable(input_), "av_frame_make_writable");
    for (int y = 0; y < options_.height; ++y)
      std::memcpy(input_->data[0] + static_cast<ptrdiff_t>(y) * input_->linesize[0],
                  image.Pixel(0, y), static_cast<size_t>(4 * options_.width));
    input_->pts = next_pts_++;
    if (graph_) {
      // palettegen emits its palette only at the end of the stream: frames wait in the graph.
      Check(io::Ffmpeg().av_buffersrc_add_frame_flags(source_, input_, AV_BUFFERSRC_FLAG_KEEP_REF),
            "feeding the palette filter");
      DrainGraph();
      return;
    }
    Check(io::Ffmpeg().av_frame_make_writable(yuv_), "av_frame_make_writable");
    io::Ffmpeg().sws_scale(scaler_, input_->data, input_->linesize, 0, options_.height, yuv_->data,
                           yuv_->linesize);
    yuv_->pts = input_->pts;
    Check(io::Ffmpeg().avcodec_send_frame(codec_, yuv_), "encoding a frame");
    DrainEncoder();
  }

  void Finish() {
    if (graph_) {
      Check(io::Ffmpeg().av_buffersrc_add_frame_flags(source_, nullptr, 0),
            "closing the palette filter");
      DrainGraph();
    }
    Check(io::Ffmpeg().avcodec_send_frame(codec_, nullptr), "flushing the encoder");
    DrainEncoder();
    Check(io::Ffmpeg().av_write_trailer(format_), "writing the trailer", target_);
    io::Ffmpeg().avio_flush(format_->pb);
    // A failed write (a full disk, a file-size limit) is sticky in the I/O context.
    if (format_->pb->error < 0) Check(format_->pb->error, "writing the output", target_);
    Check(io::Ffmpeg().avio_closep(&format_->pb), "closing the output", target_);
  }

 private:
  AVFrame* AllocateFrame(AVPixelFormat pixel_format) {
    AVFrame* f = CheckNotNull(io::Ffmpeg().av_frame_alloc(), "av_frame_alloc");
    f->format = pixel_format;
    f->width = options_.width;
    f->height = options_.height;
    Check(io::Ffmpeg().av_frame_get_buffer(f, 0), "av_frame_get_buffer");
    return f;
  }

  void BuildPaletteGraph() {
    graph_ = CheckNotNull(io::Ffmpeg().avfilter_graph_alloc(), "avfilter_graph_alloc");
    const std::string args = "video_size=" + std::to_string(options_.width) + "x" +
                             std::to_string(options_.height) +
                             ":pix_fmt=" + std::to_string(AV_PIX_FMT_RGBA) + ":time_base=1/" +
                             std::to_string(options_.fps) + ":pixel_aspect=1/1";
    Check(io::Ffmpeg().avfilter_graph_create_filter(&source_,
                                                    io::Ffmpeg().avfilter_get_by_name("buffer"),
                                                    "in", args.c_str(), nullptr, graph_),
          "creating the filter source");
    Check(io::Ffmpeg().avfilter_graph_create_filter(&sink_,
                                                    io::Ffmpeg().avfilter_get_by_name("buffersink"),
                                                    "out", nullptr, nullptr, graph_),
          "creating the filter sink");
    AVFilterInOut* outputs = io::Ffmpeg().avfilter_inout_alloc();
    AVFilterInOut* inputs = io::Ffmpeg().avfilter_inout_alloc();
    outputs->name = io::Ffmpeg().av_strdup("in");
    outputs->filter_ctx = source_;
    inputs->name = io::Ffmpeg().av_strdup("out");
    inputs->filter_ctx = sink_;
    const int parsed = io::Ffmpeg().avfilter_graph_parse_ptr(
        graph_,
        "[in]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a[out]",
        &inputs, &outputs, nullptr);
    io::Ffmpeg().avfilter_inout_free(&inputs);
    io::Ffmpeg().avfilter_inout_free(&outputs);
    Check(parsed, "parsing the palette filter graph");
    Check(io::Ffmpeg().avfilter_graph_config(graph_, nullptr),
          "configuring the palette filter graph");
  }

  void DrainGraph() {
    AVFrame* paletted = io::Ffmpeg().av_frame_alloc();
    int r = 0;
    while ((r = io::Ffmpeg().av_buffersink_get_frame(sink_, paletted)) >= 0) {
      const int sent = io::Ffmpeg().avcodec_send_frame(codec_, paletted);
      io::Ffmpeg().av_frame_unref(paletted);
      if (sent < 0) {
        io::Ffmpeg().av_frame_free(&paletted);
        Check(sent, "encoding a GIF frame");
      }
      DrainEncoder();
    }
    io::Ffmpeg().av_frame_free(&paletted);
    if (r != AVERROR(EAGAIN) && r != AVERROR_EOF) Check(r, "reading the palette filter");
  }

  void DrainEncoder() {
    int r = 0;
    while ((r = io::Ffmpeg().avcodec_receive_packet(codec_, packet_)) >= 0) {
      // Every frame lasts 1/fps; without a duration the MP4 edit list would end at the last
      // frame's start and players would drop that frame.
      if (packet_->duration == 0) packet_->duration = 1;
      io::Ffmpeg().av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      Check(io::Ffmpeg().av_interleaved_write_frame(format_, packet_), "writing a packet", target_);
    }
    if (r != AVERROR(EAGAIN) && r != AVERROR_EOF) Check(r, "receiving a packet");
  }

  VideoOptions options_;
  std::string target_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVPacket* packet_ = nullptr;
  AVFrame* input_ = nullptr;
  AVFrame* yuv_ = nullptr;
  SwsContext* scaler_ = nullptr;
  AVFilterGraph* graph_ = nullptr;
  AVFilterContext* source_ = nullptr;
  AVFilterContext* sink_ = nullptr;
  int64_t next_pts_ = 0;
};

constexpr size_t kQueueCapacity = 4;  // frames waiting for the encoder

}  // namespace

struct VideoWriter::Impl {
  VideoOptions options;
  AtomicFile file;
  std::unique_ptr<Encoder> encoder;
  int frames = 0;
  FrameQueue<figure::Image> queue;

  Impl(const std::string& target, const VideoOptions& o)
      : options(o),
        file(target),
        encoder(std::make_unique<Encoder>(file.TemporaryPath(), target, o)),
        queue([this](figure::Image& frame) { encoder->Encode(frame); }, kQueueCapacity) {}
};

VideoWriter::VideoWriter(const std::string& target, const VideoOptions& o) {
  if (o.fps <= 0)
    throw InputError("video: fps = " + std::to_string(o.fps) + " is not allowed; allowed: fps > 0");
  if (o.width <= 0 || o.height <= 0)
    throw InputError("video: size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     " is not allowed; allowed: width, height > 0");
  if (o.format == VideoFormat::kMp4 && (o.width % 2 || o.height % 2))
    throw InputError("video: MP4 (yuv420p) needs even dimensions, got " + std::to_string(o.width) +
                     "x" + std::to_string(o.height));
  if (o.crf < 0 || o.crf > 51) throw InputError("video: crf must lie in [0, 51]");
  io::Ffmpeg().av_log_set_level(
      AV_LOG_ERROR);  // FFmpeg's chatter (x264's banner) is not our output
  impl_ = std::make_unique<Impl>(target, o);
}

VideoWriter::~VideoWriter() = default;  // an unfinished file is removed by AtomicFile

void VideoWriter::AddFrame(figure::Image frame) {
  if (frame.width != impl_->options.width || frame.height != impl_->options.height)
    throw std::invalid_argument("VideoWriter::AddFrame: frame size differs from the video's");
  impl_->queue.Push(std::move(frame));
  ++impl_->frames;
}

namespace {

// FFmpeg's GIF muxer writes no comment: the provenance goes into a GIF89a Comment Extension
// (0x21 0xFE, data sub-blocks of at most 255 bytes, a 0 terminator) inserted before the
// trailer (0x3B) of the finished file. Only a regular file can be rewritten so (not a FIFO).
void AddGifComment(const std::string& path, const std::string& comment, const std::string& target) {
  std::error_code ec;
  if (comment.empty() || !std::filesystem::is_regular_file(path, ec)) return;
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  if (bytes.empty() || bytes.back() != '\x3B') return;  // not a complete GIF: left as it is
  bytes.pop_back();
  bytes += "\x21\xFE";
  for (std::size_t at = 0; at < comment.size(); at += 255) {
    const std::size_t n = std::min<std::size_t>(255, comment.size() - at);
    bytes += static_cast<char>(n);
    bytes.append(comment, at, n);
  }
  bytes += '\0';
  bytes += '\x3B';
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw InputError("cannot write '" + target + "': adding the GIF comment failed");
}

}  // namespace

void VideoWriter::Finish() {
  impl_->queue.Close();
  impl_->encoder->Finish();
  impl_->encoder.reset();  // closes the file before the rename
  if (impl_->options.format == VideoFormat::kGif)
    AddGifComment(impl_->file.TemporaryPath(), impl_->options.comment, impl_->file.Target());
  impl_->file.Commit();
}

double VideoWriter::EncodeSeconds() const { return impl_->queue.BusySeconds(); }

int VideoWriter::FramesAdded() const { return impl_->frames; }

}  // namespace gyrophase
