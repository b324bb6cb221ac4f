#pragma once
// The backends' factories (one source file each); use MakeContext (context.h) instead.

#include <memory>

#include "render/context.h"

namespace gyrophase::render {

std::unique_ptr<RenderContext> MakeOsmesaContext();
std::unique_ptr<RenderContext> MakeEglContext();

// dlopen of the first library of `names` that loads; throws BackendUnavailable naming the
// Debian package when none does.
void* OpenLibrary(std::initializer_list<const char*> names, const char* package);
// dlsym that throws BackendUnavailable when the symbol is missing.
void* LibrarySymbol(void* library, const char* name, const char* package);

}  // namespace gyrophase::render
