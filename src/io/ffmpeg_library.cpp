#include "io/ffmpeg_library.h"

#include <dlfcn.h>

#include <string>
#include <vector>

#include "model/error.h"

namespace gyrophase::io {
namespace {

struct Library {
  std::string soname;
  const char* package;
};

// The sonames of the headers' major versions, with Debian 12's package names.
std::vector<Library> Libraries() {
  const auto so = [](const char* name, int major) {
    return std::string(name) + ".so." + std::to_string(major);
  };
  return {{so("libavutil", LIBAVUTIL_VERSION_MAJOR), "libavutil57"},
          {so("libavcodec", LIBAVCODEC_VERSION_MAJOR), "libavcodec59"},
          {so("libavformat", LIBAVFORMAT_VERSION_MAJOR), "libavformat59"},
          {so("libavfilter", LIBAVFILTER_VERSION_MAJOR), "libavfilter8"},
          {so("libswscale", LIBSWSCALE_VERSION_MAJOR), "libswscale6"}};
}

FfmpegApi Load() {
  std::vector<void*> handles;
  for (const Library& l : Libraries()) {
    void* handle = ::dlopen(l.soname.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle)
      throw InputError("cannot load " + l.soname + " (" + ::dlerror() +
                       ") to write a video; allowed: a system with the Debian package " +
                       l.package + " (scripts/setup.sh installs it)");
    handles.push_back(handle);  // kept for the life of the process
  }
  const auto find = [&](const char* name) -> void* {
    for (void* h : handles)
      if (void* symbol = ::dlsym(h, name)) return symbol;
    throw InputError(std::string("FFmpeg's libraries lack ") + name +
                     "; allowed: FFmpeg 5.1 (Debian 12's libavcodec59 and its siblings)");
  };
  FfmpegApi api;
#define GYROPHASE_FFMPEG_RESOLVE(name) api.name = reinterpret_cast<decltype(api.name)>(find(#name));
  GYROPHASE_FFMPEG_FUNCTIONS(GYROPHASE_FFMPEG_RESOLVE)
#undef GYROPHASE_FFMPEG_RESOLVE
  return api;
}

}  // namespace

const FfmpegApi& Ffmpeg() {
  static const FfmpegApi api = Load();
  return api;
}

}  // namespace gyrophase::io
