#include "cli/figure_options.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "figure/view.h"
#include "model/error.h"

namespace gyrophase::cli {
namespace {

constexpr double kMiB = 1024.0 * 1024.0;

[[noreturn]] void Bad(const std::string& option, const std::string& value,
                      const std::string& allowed) {
  throw InputError(option + " " + value + ": " + allowed);
}

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// "AZ,EL" in degrees.
std::pair<double, double> ParseView(const std::string& text) {
  const auto angles = figure::ParseViewAngles(text);
  if (!angles)
    Bad("--view", "'" + text + "'",
        "allowed: AZ,EL in degrees (azimuth any finite angle, -90 <= elevation <= 90), "
        "e.g. --view 35,22");
  return *angles;
}

void ResolvePage(const FigureCliOptions& o, const FigureDefaults& d, FigureSettings& s) {
  if (o.dpi && !(std::isfinite(*o.dpi) && *o.dpi > 0.0))
    Bad("--dpi", Number(*o.dpi), "allowed: a positive resolution, e.g. 300 or 600");
  for (const auto& [name, px] : {std::pair{"--width", o.width_px}, {"--height", o.height_px}}) {
    if (px && *px < 1) Bad(name, std::to_string(*px), "allowed: a size of at least 1 pixel");
  }
  if (o.size) {
    const figure::PageSizeIn size = figure::ParsePageSize(*o.size);
    s.width_in = size.width_in;
    s.height_in = size.height_in;
    s.dpi = o.dpi.value_or(figure::kDefaultDpi);
  } else if (o.width_px || o.height_px) {
    // Without --dpi the page keeps its default width (or height) in inches.
    s.dpi = o.dpi ? *o.dpi : (o.width_px ? *o.width_px / d.width_in : *o.height_px / d.height_in);
    s.width_in =
        o.width_px ? *o.width_px / s.dpi : d.width_in * (*o.height_px / s.dpi) / d.height_in;
    s.height_in =
        o.height_px ? *o.height_px / s.dpi : d.height_in * (*o.width_px / s.dpi) / d.width_in;
  } else {
    s.width_in = d.width_in;
    s.height_in = d.height_in;
    s.dpi = o.dpi.value_or(figure::kDefaultDpi);
  }
  const figure::Page page{s.width_in, s.height_in, s.dpi, figure::kWhite};
  const render::PixelSize px = render::PagePixels(page);
  const std::string described =
      Number(s.width_in) + " x " + Number(s.height_in) + " in at " + Number(s.dpi) + " dpi";
  if (px.width < 1 || px.height < 1) {
    Bad("figure size", described,
        "it would be " + std::to_string(px.width) + " x " + std::to_string(px.height) +
            " px; allowed: at least 1 px each way");
  }
  const double needed =
      static_cast<double>(render::FramebufferBytes(px, s.render.msaa_samples, 1)) / kMiB;
  if (needed > static_cast<double>(o.max_framebuffer_mib)) {
    std::ostringstream allowed;
    allowed << "a figure of " << px.width << " x " << px.height << " px needs " << std::ceil(needed)
            << " MiB of framebuffer memory (4x MSAA, no supersampling), "
            << "more than the limit of " << o.max_framebuffer_mib
            << " MiB; lower --size/--dpi (or --width/--height), or raise the limit with "
               "--max-framebuffer-mib "
            << static_cast<long long>(std::ceil(needed));
    Bad("figure size", described, allowed.str());
  }
}

}  // namespace

void AddFigureOptions(CLI::App& command, FigureCliOptions& options,
                      const FigureDefaults& defaults) {
  command.add_option(
      "-o,--output", options.output,
      std::string("Write the figure as PNG to FILE.png") +
          (defaults.output ? std::string(" (default: ") + defaults.output + ")" : std::string()));
  CLI::Option* size = command.add_option(
      "--size", options.size,
      "Page size: 3.5in (single column), 7in (double), 7x5in, 89mm, ...; default " +
          Number(defaults.width_in) + "x" + Number(defaults.height_in) + "in");
  CLI::Option* width = command.add_option("--width", options.width_px, "Width in pixels");
  CLI::Option* height = command.add_option("--height", options.height_px, "Height in pixels");
  size->excludes(width)->excludes(height);
  command.add_option("--dpi", options.dpi,
                     "Resolution, dots per inch (default 300; 300-600 for print)");
  command.add_option("--style", options.style, "paper (monochrome, print-ready) or color")
      ->capture_default_str();
  if (defaults.has_view) {
    command.add_option("--view", options.view,
                       "Camera azimuth,elevation in degrees (default " +
                           Number(defaults.azimuth_deg) + "," + Number(defaults.elevation_deg) +
                           ")");
  }
  command.add_option("--backend", options.backend, "Off-screen OpenGL: osmesa, egl or auto")
      ->capture_default_str();
  if (defaults.has_legend) {
    command.add_flag("--no-legend", options.no_legend, "Leave out the legend");
    command.add_flag("--no-labels", options.no_labels,
                     "Leave out the class labels 1, 2, 3 (figure-eight, centre orbit, seam orbit)");
  }
  command
      .add_option("--max-framebuffer-mib", options.max_framebuffer_mib,
                  "Limit on the renderer's framebuffer memory, MiB")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

FigureSettings ResolveFigureOptions(const FigureCliOptions& o, const FigureDefaults& d) {
  FigureSettings s;
  s.output = o.output ? o.output : (d.output ? std::optional<std::string>(d.output) : std::nullopt);
  if (s.output) {
    std::string extension = std::filesystem::path(*s.output).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension != ".png")
      Bad("-o", "'" + *s.output + "'", "allowed: a file name ending in .png (figures are PNG)");
  }
  s.style_name = figure::ParseStyleName(o.style);
  s.style = figure::MakeStyle(s.style_name);
  s.backend = render::ParseBackend(o.backend);
  s.render.max_framebuffer_mib = o.max_framebuffer_mib;
  s.azimuth_deg = d.azimuth_deg;
  s.elevation_deg = d.elevation_deg;
  if (o.view) std::tie(s.azimuth_deg, s.elevation_deg) = ParseView(*o.view);
  s.legend = !o.no_legend;
  s.class_labels = !o.no_labels;
  ResolvePage(o, d, s);
  return s;
}

std::string FigureSettings::Describe() const {
  const render::PixelSize px = render::PagePixels({width_in, height_in, dpi, figure::kWhite});
  std::ostringstream out;
  out << "style=" << figure::ToString(style_name) << " size=" << width_in << "x" << height_in
      << "in dpi=" << dpi << " px=" << px.width << "x" << px.height << " view=" << azimuth_deg
      << "," << elevation_deg;
  if (!legend) out << " legend=off";
  if (!class_labels) out << " labels=off";
  return out.str();
}

plot::PortraitFigureOptions PortraitFigureOptionsFrom(const FigureSettings& settings) {
  plot::PortraitFigureOptions options;
  options.style = settings.style;
  options.width_in = settings.width_in;
  options.height_in = settings.height_in;
  options.dpi = settings.dpi;
  options.azimuth_deg = settings.azimuth_deg;
  options.elevation_deg = settings.elevation_deg;
  options.legend = settings.legend;
  options.class_labels = settings.class_labels;
  return options;
}

plot::SpinUpFigureOptions SpinUpFigureOptionsFrom(const FigureSettings& settings) {
  plot::SpinUpFigureOptions options;
  options.style = settings.style;
  options.width_in = settings.width_in;
  options.height_in = settings.height_in;
  options.dpi = settings.dpi;
  return options;
}

std::vector<io::PngText> FigureProvenance(const std::string& command, const Scene& scene,
                                          const FigureSettings& settings) {
  return {{"Software", std::string("gyrophase ") + GYROPHASE_VERSION},
          {"gyrophase command", command},
          {"gyrophase scene", scene.name},
          {"gyrophase scene sha256", scene.sha256},
          {"gyrophase figure", settings.Describe()},
          {"gyrophase render", std::string("backend=") + render::BackendName(settings.backend) +
                                   " " + settings.render.Describe()}};
}

std::string FigureOutput::Written() const {
  const render::PixelSize px =
      render::PagePixels({settings_.width_in, settings_.height_in, settings_.dpi, figure::kWhite});
  std::ostringstream out;
  out << "Figure: " << file_.Target() << " (" << px.width << " x " << px.height << " px, "
      << settings_.width_in << " x " << settings_.height_in << " in at " << settings_.dpi
      << " dpi)\n";
  return out.str();
}

FigureOutput::FigureOutput(const FigureSettings& settings)
    : settings_(settings), file_(settings.output.value_or("")) {}

void FigureOutput::Write(const figure::Figure& figure, const std::vector<io::PngText>& text) {
  const auto context = render::MakeContext(settings_.backend);
  render::Renderer renderer(*context);
  const figure::Image image = renderer.Render(figure, settings_.render);
  const std::vector<std::uint8_t> png = io::EncodePng(image, text);
  {
    std::ofstream out(file_.TemporaryPath(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    if (!out) throw InputError("cannot write '" + file_.Target() + "': " + std::strerror(errno));
  }
  file_.Commit();
  for (const std::string& note : figure.notes) std::cerr << "gyrophase: note: " << note << "\n";
}

}  // namespace gyrophase::cli
