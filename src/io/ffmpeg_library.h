#pragma once
// FFmpeg's libraries (libavcodec, libavformat, libavfilter, libavutil, libswscale), loaded at
// run time on first use, as the renderer loads OSMesa: only the commands that write a video
// pay for loading them and their ~170 dependencies (the codecs' libraries), so that the other
// commands start in milliseconds (docs: README "Benchmarks", start-up). The functions are those
// of the headers this file includes, resolved with dlsym from the sonames of the headers'
// major versions (libavcodec.so.59 for FFmpeg 5.1 on Debian 12).
//
// Failure: InputError naming the library and the Debian package to install when a library or
// a function is missing.

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace gyrophase::io {

// X(name) for every FFmpeg function gyrophase calls.
#define GYROPHASE_FFMPEG_FUNCTIONS(X) \
  X(av_buffersink_get_frame)          \
  X(av_buffersrc_add_frame_flags)     \
  X(av_dict_free)                     \
  X(av_dict_set)                      \
  X(av_frame_alloc)                   \
  X(av_frame_free)                    \
  X(av_frame_get_buffer)              \
  X(av_frame_make_writable)           \
  X(av_frame_unref)                   \
  X(av_interleaved_write_frame)       \
  X(av_log_set_level)                 \
  X(av_opt_set)                       \
  X(av_packet_alloc)                  \
  X(av_packet_free)                   \
  X(av_packet_rescale_ts)             \
  X(av_strdup)                        \
  X(av_strerror)                      \
  X(av_write_trailer)                 \
  X(avcodec_alloc_context3)           \
  X(avcodec_find_encoder)             \
  X(avcodec_find_encoder_by_name)     \
  X(avcodec_free_context)             \
  X(avcodec_open2)                    \
  X(avcodec_parameters_from_context)  \
  X(avcodec_receive_packet)           \
  X(avcodec_send_frame)               \
  X(avfilter_get_by_name)             \
  X(avfilter_graph_alloc)             \
  X(avfilter_graph_config)            \
  X(avfilter_graph_create_filter)     \
  X(avfilter_graph_free)              \
  X(avfilter_graph_parse_ptr)         \
  X(avfilter_inout_alloc)             \
  X(avfilter_inout_free)              \
  X(avformat_alloc_output_context2)   \
  X(avformat_free_context)            \
  X(avformat_new_stream)              \
  X(avformat_write_header)            \
  X(avio_closep)                      \
  X(avio_flush)                       \
  X(avio_open)                        \
  X(sws_freeContext)                  \
  X(sws_getCoefficients)              \
  X(sws_getContext)                   \
  X(sws_scale)                        \
  X(sws_setColorspaceDetails)

struct FfmpegApi {
#define GYROPHASE_FFMPEG_POINTER(name) decltype(&::name) name = nullptr;
  GYROPHASE_FFMPEG_FUNCTIONS(GYROPHASE_FFMPEG_POINTER)
#undef GYROPHASE_FFMPEG_POINTER
};

// The functions, loaded once per process (thread-safe); throws InputError as above.
const FfmpegApi& Ffmpeg();

}  // namespace gyrophase::io
