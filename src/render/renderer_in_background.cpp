#include "render/renderer_in_background.h"

#include <exception>
#include <utility>

#include "render/huge_pages.h"

namespace gyrophase::render {
namespace {

constexpr std::size_t kContextHeapBytes = std::size_t{16} << 20;

}  // namespace

RendererInBackground::RendererInBackground(Backend backend) {
  PinLlvmpipeCodePath();  // setenv here, not beside this thread's other work
  future_ = std::async(std::launch::async, [backend] {
    Made made;
    // Mesa's and LLVM's own allocations while the context is made (about 10 MiB, in this
    // thread's heap) from huge pages too.
    ReserveHugePageHeap(kContextHeapBytes);
    made.context = MakeContext(backend);
    made.renderer = std::make_unique<Renderer>(*made.context);
    made.context->ReleaseCurrent();
    return made;
  });
}

RendererInBackground::~RendererInBackground() {
  try {
    if (future_.valid()) made_ = future_.get();
    if (made_.context) made_.context->MakeCurrent();
  } catch (...) {  // the worker's failure was the caller's to see through Get()
  }
  made_.renderer.reset();  // its GL objects, with its context current
  made_.context.reset();
}

Renderer& RendererInBackground::Get() {
  if (future_.valid()) {
    try {
      made_ = future_.get();
    } catch (...) {
      failure_ = std::current_exception();
    }
  }
  if (failure_) std::rethrow_exception(failure_);  // on every call, not just the first
  made_.context->MakeCurrent();
  return *made_.renderer;
}

}  // namespace gyrophase::render
