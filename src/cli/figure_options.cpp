#include "cli/figure_options.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/verbosity.h"
#include "figure/layout_audit.h"
#include "io/layout_json.h"
#include "model/error.h"
#include "model/real_roots.h"
#include "render/context.h"
#include "render/huge_pages.h"
#include "render/render_budget.h"
#include "render/renderer.h"
#include "vector/latex_overlay.h"
#include "vector/vector_writer.h"

namespace gyrophase::cli {

FigureCliOptions::FigureCliOptions(CLI::App& app, FigureCommand command) : command_(command) {
  for (const FigureOptionSpec& spec : FigureOptionSpecs()) {
    if (!spec.TakenBy(command)) continue;
    const std::string name = spec.name;
    std::string help = spec.help;
    const std::string fallback = DefaultText(command, name);
    if (!fallback.empty()) help += " (default " + fallback + ")";
    std::string& value = values_[name];
    CLI::Option* option = spec.value_name == nullptr
                              ? app.add_flag_callback(
                                    "--" + name, [&value] { value = "true"; }, help)
                              : app.add_option("--" + name, value, help);
    if (spec.value_name != nullptr) option->type_name(spec.value_name);
    options_[name] = option;
  }
  options_["layout-report"] =
      app.add_option("--layout-report", layout_report_,
                     "Write the figure's layout audit (every text, marker, arrow and curve with "
                     "its page box and what it overlaps) as JSON to FILE.json")
          ->type_name("FILE.json");
}

bool FigureCliOptions::Given(const std::string& name) const {
  const auto it = options_.find(name);
  return it != options_.end() && it->second->count() > 0;
}

void FigureCliOptions::RequireNoneGiven(const std::string& allowed) const {
  if (layout_report_)
    throw InputError("--layout-report " + *layout_report_ + ": allowed: " + allowed);
  for (const FigureOptionSpec& spec : FigureOptionSpecs())
    if (Given(spec.name))
      throw InputError("--" + std::string(spec.name) +
                       (spec.value_name ? " " + values_.at(spec.name) : std::string()) +
                       ": allowed: " + allowed);
}

FigureRequest FigureCliOptions::Request() const {
  std::vector<RequestOption> given;
  for (const FigureOptionSpec& spec : FigureOptionSpecs())
    if (Given(spec.name)) given.push_back({spec.name, values_.at(spec.name)});
  return ParseFigureRequest(command_, given, {"", true});
}

std::vector<io::PngText> FigureProvenance(const Scene& scene, const FigureRequest& request) {
  std::vector<io::PngText> text = {{"Software", std::string("gyrophase ") + GYROPHASE_VERSION},
                                   {"gyrophase command", ToString(request.command)},
                                   {"gyrophase scene", scene.name},
                                   {"gyrophase scene sha256", scene.sha256}};
  if (!scene.overrides.empty()) {
    std::string overrides;
    for (const std::string& o : scene.overrides) overrides += (overrides.empty() ? "" : "\n") + o;
    text.push_back({"gyrophase scene overrides", overrides});
  }
  text.push_back({"gyrophase figure", request.Describe()});
  text.push_back({"gyrophase render", std::string("backend=") +
                                          render::BackendName(request.backend) + " " +
                                          RenderOptionsOf(request).Describe()});
  return text;
}

void RequireFigureTarget(const std::string& option, const std::string& target) {
  std::string extension = std::filesystem::path(target).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".png" && !vector::VectorFormatOfFile(target))
    throw InputError(option + " '" + target +
                     "': allowed: a file name ending in .png, .pdf, .svg, .eps or .ps (the "
                     "format follows the extension)");
}

FigureOutput::FigureOutput(const std::string& target, const FigureRequest& request,
                           const std::optional<std::string>& layout_report)
    : request_(request),
      file_((RequireFigureTarget("-o", target), target)),
      layout_report_(layout_report) {
  if (request.latex_text) {
    if (vector::VectorFormatOfFile(target) != vector::VectorFormat::kPdf)
      throw InputError("--text latex -o " + target +
                       ": allowed only with -o FILE.pdf (the overlay is FILE.pdf_tex)");
    overlay_.emplace(target + "_tex");
  }
  if (layout_report_) RequireDistinctOutputs({{"-o", target}, {"--layout-report", layout_report_}});
  if (!vector::VectorFormatOfFile(target)) {
    // Before the background thread holds the dynamic loader's lock through its dlopen: the
    // scene's exact root isolation on this thread would wait for it (real_roots.h).
    PrepareRootIsolationOnThisThread();
    // The render's buffers (at the requested supersampling, 1 for auto, without meshes: the
    // usual case) from huge pages, on this thread, which renders (huge_pages.h). The bytes
    // FramebufferBytes counts for the image, which Write does not make (it streams the rows),
    // stay in the reservation as room for this thread's other allocations before the render
    // (the solve, the figure, the encoder): without them, 2048² page faults rise from 4 700 to
    // 7 300.
    const render::RenderOptions options = RenderOptionsOf(request);
    render::ReserveHugePageHeap(render::FramebufferBytes(render::BandedLayout(
        RequestPixels(request), options, std::max(1, options.supersample), false)));
    renderer_ = std::make_unique<render::RendererInBackground>(request.backend);
  }
}

std::string FigureOutput::Written() const {
  std::ostringstream out;
  if (vector::VectorFormatOfFile(file_.Target())) {
    out << "Figure: " << file_.Target() << " (" << 72.0 * request_.width_in << " x "
        << 72.0 * request_.height_in << " pt, " << request_.width_in << " x " << request_.height_in
        << " in, vector)\n";
    return out.str();
  }
  const render::PixelSize px = RequestPixels(request_);
  out << "Figure: " << file_.Target() << " (" << px.width << " x " << px.height << " px, "
      << request_.width_in << " x " << request_.height_in << " in at " << request_.dpi << " dpi)\n";
  return out.str();
}

void FigureOutput::Write(const figure::Figure& figure, const std::vector<io::PngText>& text) {
  std::string bytes;
  if (const auto format = vector::VectorFormatOfFile(file_.Target())) {
    // The PNG's provenance as the file's metadata: no GL context is needed.
    vector::VectorMetadata metadata;
    for (const io::PngText& t : text) {
      if (t.key == "Software") metadata.creator = t.value;
      if (t.key == "gyrophase command") metadata.title = "gyrophase " + t.value;
      if (t.key == "gyrophase scene") metadata.title += ": " + t.value;
      if (t.key != "Software")
        metadata.subject += (metadata.subject.empty() ? "" : "; ") + t.key + ": " + t.value;
    }
    const figure::FontSet fonts;
    bytes = vector::WriteVector(figure, *format, metadata, fonts, !overlay_);
    if (overlay_)
      overlay_->Write(vector::LatexOverlay(
          figure, fonts, std::filesystem::path(file_.Target()).filename().string(),
          metadata.creator));
  } else {
    // Row by row into the encoder as the bands are read back, its channels foreseen from the
    // figure's colours (figure.h AllColoursGrey) and page; a row they would not keep (which the
    // renderer's channel-symmetric operations do not make) sends it back to the whole image.
    render::Renderer& renderer = renderer_->Get();
    const render::RenderOptions options = RenderOptionsOf(request_);
    figure::ValidateFigure(figure);  // before its page's pixel size is read
    const render::PixelSize px = render::PagePixels(figure.page);
    std::vector<std::uint8_t> png;
    {
      io::PngRowEncoder encoder(px.width, px.height,
                                {figure::AllColoursGrey(figure), figure.page.background.a == 1.0},
                                text, request_.dpi);
      bool kept = true;
      renderer.RenderRows(figure, options,
                          [&](int, const std::uint8_t* row) { kept = kept && encoder.Row(row); });
      if (kept) png = encoder.Finish();
    }
    if (png.empty()) png = io::EncodePng(renderer.Render(figure, options), text, request_.dpi);
    bytes.assign(reinterpret_cast<const char*>(png.data()), png.size());
  }
  if (layout_report_) {
    const figure::FontSet fonts;
    WriteTextOutput(*layout_report_,
                    ToJson(figure::AuditLayout(figure, fonts), figure.page).dump(2) + "\n");
  }
  file_.Write(bytes);
  file_.Commit();
  if (overlay_) overlay_->Commit();
  for (const std::string& note : figure.notes) Warnings() << "gyrophase: note: " << note << "\n";
}

}  // namespace gyrophase::cli
