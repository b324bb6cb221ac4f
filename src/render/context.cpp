#include "render/context.h"

#include <dlfcn.h>

#include <cstdlib>

#include "model/error.h"
#include "render/backends.h"

namespace gyrophase::render {

Backend ParseBackend(std::string_view name) {
  if (name == "osmesa") return Backend::kOsmesa;
  if (name == "egl") return Backend::kEgl;
  if (name == "auto") return Backend::kAuto;
  throw InputError("backend '" + std::string(name) + "' is unknown; use osmesa, egl or auto");
}

const char* BackendName(Backend backend) {
  switch (backend) {
    case Backend::kOsmesa:
      return "osmesa";
    case Backend::kEgl:
      return "egl";
    case Backend::kAuto:
      return "auto";
  }
  return "auto";
}

std::string PinLlvmpipeCodePath() {
  constexpr const char* kVariable = "LP_NATIVE_VECTOR_WIDTH";
  ::setenv(kVariable, "128", /*overwrite=*/0);
  return std::getenv(kVariable);
}

void* OpenLibrary(std::initializer_list<const char*> names, const char* package) {
  std::string reasons;
  const char* unavailable = std::getenv("GYROPHASE_UNAVAILABLE_GL_LIBRARIES");
  const bool simulated = unavailable != nullptr && std::string_view(unavailable) == "1";
  for (const char* name : names) {
    if (simulated) {
      reasons = "GYROPHASE_UNAVAILABLE_GL_LIBRARIES=1 (a test)";
      break;
    }
    if (void* library = ::dlopen(name, RTLD_NOW | RTLD_LOCAL)) return library;
    reasons += std::string(reasons.empty() ? "" : "; ") + ::dlerror();
  }
  throw BackendUnavailable(std::string("cannot load ") + *names.begin() + " (" + reasons +
                           "): install the Debian package " + package);
}

void* LibrarySymbol(void* library, const char* name, const char* package) {
  void* symbol = ::dlsym(library, name);
  if (symbol == nullptr) {
    throw BackendUnavailable(std::string("the library lacks ") + name +
                             ": install a current version of the Debian package " + package);
  }
  return symbol;
}

std::unique_ptr<RenderContext> MakeContext(Backend backend) {
  PinLlvmpipeCodePath();
  switch (backend) {
    case Backend::kOsmesa:
      return MakeOsmesaContext();
    case Backend::kEgl:
      return MakeEglContext();
    case Backend::kAuto:
      break;
  }
  try {
    return MakeOsmesaContext();
  } catch (const BackendUnavailable& osmesa) {
    try {
      return MakeEglContext();
    } catch (const BackendUnavailable& egl) {
      throw BackendUnavailable(std::string("no rendering backend starts. OSMesa: ") +
                               osmesa.what() + ". EGL: " + egl.what());
    }
  }
}

}  // namespace gyrophase::render
