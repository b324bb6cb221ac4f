#include "regress/pdf_raster.h"

#include <stdlib.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "io/child_process.h"
#include "io/png.h"
#include "io/temporary_files.h"
#include "model/error.h"
#include "regress/environment_key.h"

namespace gyrophase::regress {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPdftoppm = "pdftoppm";

// A fresh folder only this process can use, removed with what is in it.
class PrivateFolder {
 public:
  PrivateFolder() {
    std::string pattern = (fs::temp_directory_path() / "gyrophase-pdf-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("mkdtemp " + pattern + " failed");
    path_ = pattern;
    live_.Track(path_, true);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  ~PrivateFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  LiveTemporary live_;
};

std::string Shortest(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

}  // namespace

std::string PopplerVersion() {
  const ProgramRun run = RunProgram({kPdftoppm, "-v"});
  if (!run.started) return "none";
  return VersionAfter(run.output, "version");
}

figure::Image RasterisePdf(std::string_view pdf, double dpi, const std::string& where) {
  if (!(dpi > 0.0)) throw std::invalid_argument("RasterisePdf: dpi must be positive");
  const PrivateFolder folder;
  const fs::path input = folder.path() / "figure.pdf";
  {
    std::ofstream out(input, std::ios::binary);
    out.write(pdf.data(), static_cast<std::streamsize>(pdf.size()));
    if (!out.flush()) throw std::runtime_error("cannot write " + input.string());
  }
  const fs::path root = folder.path() / "figure";
  const ProgramRun run = RunProgram(
      {kPdftoppm, "-r", Shortest(dpi), "-png", "-singlefile", input.string(), root.string()});
  if (!run.started)
    throw InputError(where + ": format = \"pdf\": " + run.output +
                     "; the PDF cases are rasterised by poppler's pdftoppm (Debian: apt-get "
                     "install poppler-utils)");
  if (run.exit_status != 0)
    throw std::runtime_error(where + ": pdftoppm failed with exit status " +
                             std::to_string(run.exit_status) + ": " + run.output);
  return io::ReadPng(root.string() + ".png").image;
}

}  // namespace gyrophase::regress
