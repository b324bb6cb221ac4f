#pragma once
// A Renderer made on a worker thread while the caller computes what it will draw: loading
// Mesa (dlopen and its relocations), creating the context and compiling the shader programs
// take about 100 ms on a 2-core machine, which then overlap the physics and the figure's layout instead of adding
// to them. One context, made once per figure output.
//
// The worker makes the context current, builds the Renderer (renderer.h) and releases the
// context; Get() waits for it and makes the context current on the calling thread, where the
// Renderer is then used and destroyed. The worker first reserves its heap for huge pages
// (huge_pages.h: Mesa's and LLVM's allocations while the context is made), which sets
// malloc's thresholds for the process: a class for a process that renders and exits (the CLI).

#include <exception>
#include <future>
#include <memory>

#include "render/context.h"
#include "render/renderer.h"

namespace gyrophase::render {

class RendererInBackground {
 public:
  // Starts the worker. Sets LP_NATIVE_VECTOR_WIDTH first, on this thread (context.h).
  explicit RendererInBackground(Backend backend);
  // Waits for the worker (if Get() was not called) and frees the Renderer and its context
  // with the context current on this thread; a failure of the worker is not reported here.
  ~RendererInBackground();
  RendererInBackground(const RendererInBackground&) = delete;
  RendererInBackground& operator=(const RendererInBackground&) = delete;

  // Waits for the worker and makes the context current on the calling thread; rethrows what
  // the worker threw (BackendUnavailable, std::runtime_error with a shader log), at every
  // call.
  Renderer& Get();

 private:
  struct Made {
    std::unique_ptr<RenderContext> context;
    std::unique_ptr<Renderer> renderer;
  };
  std::future<Made> future_;
  Made made_;
  std::exception_ptr failure_;  // what the worker threw
};

}  // namespace gyrophase::render
