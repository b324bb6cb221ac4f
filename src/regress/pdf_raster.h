#pragma once
// The golden set's vector cases (manifest.h, format = "pdf") are hashed as the PDF rasterised
// by poppler's pdftoppm, the tool a journal's pipeline previews figures with: the pixels of
// `pdftoppm -r DPI -png -singlefile`. Its version is part of the environment key
// (environment_key.h), the way Mesa's is for the GL cases.
//
// pdftoppm is run from PATH (io/child_process.h) on a PDF written to a fresh private folder
// under the system temporary directory, removed afterwards (and on SIGINT/SIGTERM, see
// io/temporary_files.h).

#include <string>
#include <string_view>

#include "figure/image.h"

namespace gyrophase::regress {

// "22.02.0" as `pdftoppm -v` reports it; "none" when there is no pdftoppm on PATH.
std::string PopplerVersion();

// One page of `pdf` at `dpi` (> 0). InputError when pdftoppm is not installed (naming the
// package, poppler-utils) or `where` cannot be rasterised; `where` names the case in messages.
figure::Image RasterisePdf(std::string_view pdf, double dpi, const std::string& where);

}  // namespace gyrophase::regress
