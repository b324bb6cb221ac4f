#pragma once
// Off-screen OpenGL contexts: a small interface with two backends.
//
// - OSMesa (the default): Mesa's off-screen library, llvmpipe. Mesa 25.1 removed it.
// - EGL surfaceless (EGL_MESA_platform_surfaceless): no window system; on Mesa it is the same
//   llvmpipe, and it is the path to a GPU driver.
// Both give an OpenGL 3.3 (or later) core-profile context; the renderer draws into its own
// framebuffer objects. Each backend loads its library at run time (dlopen), so one binary
// carries both and runs where only one is installed; only the backend's own source file
// includes its headers.
//
// Determinism: before the first context, MakeContext sets LP_NATIVE_VECTOR_WIDTH=128 unless
// the user set it, so llvmpipe takes the same code path on every x86-64 CPU (same pixels on
// any machine, run after run, and through both backends).
//
// A backend that cannot start is the machine's state, not a bug: BackendUnavailable is an
// InputError (exit status 2), its message names the Debian package to install. For tests, the
// environment variable GYROPHASE_UNAVAILABLE_GL_LIBRARIES=1 makes every GL library fail to
// load, as on a machine without libOSMesa and libEGL.

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "model/error.h"

namespace gyrophase::render {

enum class Backend { kOsmesa, kEgl, kAuto };

// "osmesa", "egl", "auto"; anything else throws InputError listing those.
Backend ParseBackend(std::string_view name);
const char* BackendName(Backend backend);

// A backend that cannot start: the message says why and which Debian package provides it.
class BackendUnavailable : public InputError {
 public:
  using InputError::InputError;
};

class RenderContext {
 public:
  virtual ~RenderContext() = default;
  // kOsmesa or kEgl (never kAuto).
  virtual Backend backend() const = 0;
  // Entry point of a GL function (core or extension) for this context; nullptr if absent.
  virtual void* GetProcAddress(const char* name) const = 0;
  // Makes this context current on the calling thread (contexts are current once made).
  virtual void MakeCurrent() = 0;
  // Makes no context current on the calling thread, so that another thread may make this one
  // current (render/renderer_in_background.h).
  virtual void ReleaseCurrent() = 0;
};

// Sets LP_NATIVE_VECTOR_WIDTH=128 unless the environment already has it; returns its value.
std::string PinLlvmpipeCodePath();

// Creates and makes current a context. kAuto tries OSMesa, then EGL. Throws BackendUnavailable.
std::unique_ptr<RenderContext> MakeContext(Backend backend);

}  // namespace gyrophase::render
