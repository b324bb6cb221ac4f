#pragma once
// The figure options of a command on the command line: the vocabulary of
// pipeline/figure_request.h registered on a CLI11 subcommand (one option per FigureOptionSpec
// that the command takes, with the default from DefaultFigureRequest in its help), collected as
// written and parsed by ParseFigureRequest — the parser that golden-manifest cases go through
// too. Also the output of a figure (FigureOutput) and its provenance.
//
// Usage in a command (e.g. portrait_command.cpp):
//   auto figure = std::make_shared<FigureCliOptions>(*cmd, FigureCommand::kPortrait);
//   ... in the callback, before any expensive work:
//   const FigureRequest request = figure->Request();   // InputError (exit 2) on bad options
//   FigureOutput output(path, request);                 // checks that the target can be written
//   output.Write(figure, FigureProvenance(scene, request));
//
// A figure's notes (figure.h: what the builder left out for lack of room) are printed to
// stderr as "gyrophase: note: ..." when it is written. Every figure command also takes
// --layout-report FILE.json (FigureCliOptions::LayoutReport, FigureOutput).

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "io/atomic_output.h"
#include "io/png.h"
#include "model/scene.h"
#include "pipeline/figure_request.h"
#include "render/renderer_in_background.h"

namespace gyrophase::cli {

class FigureCliOptions {
 public:
  // Registers the options of `command` on `app`.
  FigureCliOptions(CLI::App& app, FigureCommand command);
  FigureCliOptions(const FigureCliOptions&) = delete;
  FigureCliOptions& operator=(const FigureCliOptions&) = delete;

  // After CLI11 has parsed: the options given, parsed (throws InputError).
  FigureRequest Request() const;
  // Whether an option was given on the command line.
  bool Given(const std::string& name) const;
  // Throws InputError "--NAME VALUE: allowed: <allowed>" when any figure option was given: for
  // a run that draws no figure (e.g. spinup without -o), where it would be silently dropped.
  void RequireNoneGiven(const std::string& allowed) const;
  // --layout-report FILE.json: where the figure's layout audit goes, if given.
  const std::optional<std::string>& LayoutReport() const { return layout_report_; }

 private:
  std::optional<std::string> layout_report_;
  FigureCommand command_;
  std::map<std::string, std::string> values_;  // by name; flags hold "true"
  std::map<std::string, CLI::Option*> options_;
};

// PNG text chunks: Software (gyrophase version), the command, the scene's name and the SHA-256
// of its text (Scene::sha256), its overrides (--set KEY=VALUE, one per line in the order
// applied; only when there are any), the request (FigureRequest::Describe) and the render
// options. Never a timestamp or a host name.
std::vector<io::PngText> FigureProvenance(const Scene& scene, const FigureRequest& request);

// The target of a figure, claimed before the work: the constructor checks that the output can
// be written (directory exists and is writable, target not a directory) and that its name ends
// in .png, so that a bad path fails fast; Write renders with the request's backend, encodes the
// PNG and writes it atomically (io/atomic_output.h).
class FigureOutput {
 public:
  // `layout_report`: also write the figure's layout audit (figure/layout_audit.h) there as
  // JSON (io/layout_json.h).
  FigureOutput(const std::string& target, const FigureRequest& request,
               const std::optional<std::string>& layout_report = std::nullopt);
  void Write(const figure::Figure& figure, const std::vector<io::PngText>& text);
  // After Write: "Figure: FILE (W x H px, w x h in at D dpi)\n", for the command's report.
  std::string Written() const;

 private:
  const FigureRequest& request_;
  AtomicFile file_;
  // A raster target's renderer, made while the command computes the figure.
  std::unique_ptr<render::RendererInBackground> renderer_;
  std::optional<AtomicFile> overlay_;  // FILE.pdf_tex with --text latex
  std::optional<std::string> layout_report_;
};

// Throws InputError unless `target` ends in .png, .pdf, .svg, .eps or .ps (any case); `option`
// names it in the message.
void RequireFigureTarget(const std::string& option, const std::string& target);

}  // namespace gyrophase::cli
