// EGL surfaceless backend (EGL_MESA_platform_surfaceless): no window system, no surface; the
// renderer draws into framebuffer objects. libEGL (Debian package libegl1) is loaded at run
// time; Mesa's EGL driver and llvmpipe come with libegl-mesa0 and libgl1-mesa-dri.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>

#include "render/backends.h"

namespace gyrophase::render {
namespace {

constexpr const char* kPackage = "libegl1 (with libegl-mesa0 and libgl1-mesa-dri)";

bool HasExtension(const char* list, std::string_view name) {
  const std::string_view all = list == nullptr ? "" : list;
  for (std::size_t start = 0; start < all.size();) {
    const std::size_t end = std::min(all.find(' ', start), all.size());
    if (all.substr(start, end - start) == name) return true;
    start = end + 1;
  }
  return false;
}

class EglContext final : public RenderContext {
 public:
  EglContext() {
    library_ = OpenLibrary({"libEGL.so.1", "libEGL.so"}, kPackage);
    get_proc_ = Symbol<decltype(&eglGetProcAddress)>("eglGetProcAddress");
    query_string_ = Symbol<decltype(&eglQueryString)>("eglQueryString");
    get_error_ = Symbol<decltype(&eglGetError)>("eglGetError");
    make_current_ = Symbol<decltype(&eglMakeCurrent)>("eglMakeCurrent");
    terminate_ = Symbol<decltype(&eglTerminate)>("eglTerminate");
    destroy_context_ = Symbol<decltype(&eglDestroyContext)>("eglDestroyContext");

    const char* client_extensions = query_string_(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!HasExtension(client_extensions, "EGL_MESA_platform_surfaceless") ||
        !HasExtension(client_extensions, "EGL_EXT_platform_base")) {
      throw BackendUnavailable(
          "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless): install the "
          "Debian packages libegl-mesa0 and libgl1-mesa-dri");
    }
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc_("eglGetPlatformDisplayEXT"));
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY ||
        !Symbol<decltype(&eglInitialize)>("eglInitialize")(display_, &major, &minor)) {
      Fail("cannot initialise the surfaceless EGL display");
    }
    const char* display_extensions = query_string_(display_, EGL_EXTENSIONS);
    if (!HasExtension(display_extensions, "EGL_KHR_no_config_context") ||
        !HasExtension(display_extensions, "EGL_KHR_surfaceless_context")) {
      Fail("the EGL driver lacks EGL_KHR_no_config_context or EGL_KHR_surfaceless_context");
    }
    if (!Symbol<decltype(&eglBindAPI)>("eglBindAPI")(EGL_OPENGL_API)) {
      Fail("the EGL driver has no desktop OpenGL");
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 3,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    context_ = Symbol<decltype(&eglCreateContext)>("eglCreateContext")(display_, EGL_NO_CONFIG_KHR,
                                                                       EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) Fail("cannot create an OpenGL 3.3 core-profile context");
    MakeCurrent();
  }
  ~EglContext() override {
    make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    destroy_context_(display_, context_);
    terminate_(display_);
  }

  Backend backend() const override { return Backend::kEgl; }
  void* GetProcAddress(const char* name) const override {
    return reinterpret_cast<void*>(get_proc_(name));
  }
  void MakeCurrent() override {
    if (!make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      Fail("eglMakeCurrent without a surface failed");
    }
  }
  void ReleaseCurrent() override {
    make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

 private:
  template <typename Function>
  Function Symbol(const char* name) {
    return reinterpret_cast<Function>(LibrarySymbol(library_, name, kPackage));
  }
  [[noreturn]] void Fail(const std::string& what) const {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(get_error_()));
    if (display_ != EGL_NO_DISPLAY) terminate_(display_);
    throw BackendUnavailable("EGL: " + what + " (EGL error " + code +
                             "): install the Debian packages libegl-mesa0 and libgl1-mesa-dri");
  }

  void* library_ = nullptr;  // never closed: EGL drivers do not support unloading
  decltype(&eglGetProcAddress) get_proc_ = nullptr;
  decltype(&eglQueryString) query_string_ = nullptr;
  decltype(&eglGetError) get_error_ = nullptr;
  decltype(&eglMakeCurrent) make_current_ = nullptr;
  decltype(&eglTerminate) terminate_ = nullptr;
  decltype(&eglDestroyContext) destroy_context_ = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<RenderContext> MakeEglContext() { return std::make_unique<EglContext>(); }

}  // namespace gyrophase::render
