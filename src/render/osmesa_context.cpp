// OSMesa backend: Mesa's off-screen library (Debian package libosmesa6), loaded at run time.
#include <GL/osmesa.h>

#include <array>
#include <string>

#include "render/backends.h"

namespace gyrophase::render {
namespace {

constexpr const char* kPackage = "libosmesa6";

class OsmesaContext final : public RenderContext {
 public:
  OsmesaContext() {
    library_ = OpenLibrary({"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}, kPackage);
    create_ = Symbol<decltype(&OSMesaCreateContextAttribs)>("OSMesaCreateContextAttribs");
    make_current_ = Symbol<decltype(&OSMesaMakeCurrent)>("OSMesaMakeCurrent");
    destroy_ = Symbol<decltype(&OSMesaDestroyContext)>("OSMesaDestroyContext");
    get_proc_ = Symbol<decltype(&OSMesaGetProcAddress)>("OSMesaGetProcAddress");
    // No depth or stencil in OSMesa's own buffer: the renderer draws into framebuffer objects.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = create_(attributes, nullptr);
    if (context_ == nullptr) {
      throw BackendUnavailable(
          "OSMesa cannot create an OpenGL 3.3 core-profile context (OSMesa older than Mesa "
          "12?): install a current libosmesa6, or use --backend egl");
    }
    MakeCurrent();
  }
  ~OsmesaContext() override { destroy_(context_); }

  Backend backend() const override { return Backend::kOsmesa; }
  void* GetProcAddress(const char* name) const override {
    return reinterpret_cast<void*>(get_proc_(name));
  }
  void MakeCurrent() override {
    if (!make_current_(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw BackendUnavailable("OSMesaMakeCurrent failed");
    }
  }
  void ReleaseCurrent() override { make_current_(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

 private:
  template <typename Function>
  Function Symbol(const char* name) {
    return reinterpret_cast<Function>(LibrarySymbol(library_, name, kPackage));
  }

  void* library_ = nullptr;  // never closed: Mesa does not support unloading
  decltype(&OSMesaCreateContextAttribs) create_ = nullptr;
  decltype(&OSMesaMakeCurrent) make_current_ = nullptr;
  decltype(&OSMesaDestroyContext) destroy_ = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_ = nullptr;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> buffer_{};  // 1×1 default framebuffer, never drawn into
};

}  // namespace

std::unique_ptr<RenderContext> MakeOsmesaContext() { return std::make_unique<OsmesaContext>(); }

}  // namespace gyrophase::render
