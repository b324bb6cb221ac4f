#include "pipeline/figure_request.h"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "figure/view.h"
#include "model/error.h"
#include "plot/atlas_figure.h"
#include "plot/portrait_figure.h"
#include "plot/spinup_figure.h"

namespace gyrophase {
namespace {

// Largest page side in pixels: llvmpipe's GL_MAX_RENDERBUFFER_SIZE.
constexpr long long kMaxPageSidePx = 16384;
constexpr double kMiB = 1024.0 * 1024.0;

//                                                            portrait spinup animate demo sweep
constexpr FigureOptionSpec kSpecs[] = {
    {"size", "SIZE", "Page size: 3.5in (single column), 7in (double), 7x5in, 89mm, 10cm, 252pt",
     true, true, true, true, true},
    {"width", "W", "Page width in pixels (instead of --size)", true, true, true, false, true},
    {"height", "H", "Page height in pixels (instead of --size)", true, true, true, false, true},
    {"dpi", "D", "Resolution, dots per inch (300-600 for print)", true, true, true, true, true},
    {"style", "STYLE", "paper (monochrome, print-ready) or color (Okabe-Ito)", true, true, true,
     false, true},
    {"camera", "AZ,EL", "Camera azimuth,elevation in degrees (-90 <= EL <= 90)", true, false, true,
     false, false},
    {"text", "KIND",
     "embedded, or latex: -o FILE.pdf without its labels plus FILE.pdf_tex, a LaTeX overlay", true,
     true, true, false, true},
    {"backend", "NAME", "Off-screen OpenGL: auto (OSMesa, else EGL), osmesa or egl", true, true,
     true, false, true},
    {"max-framebuffer-mib", "N", "Limit on the renderer's framebuffer memory, MiB", true, true,
     true, false, true},
    {"orbits", "N", "Representative orbits per family", true, false, false, false, false},
    {"levels", "U,...", "Orbits at these levels U in every family holding them (not with --orbits)",
     true, false, false, false, false},
    {"projection", "KIND", "orthographic, two-hemispheres (near and far discs) or equal-area", true,
     false, false, false, false},
    {"no-legend", nullptr, "Leave out the legend", true, false, false, false, false},
    {"no-labels", nullptr, "Leave out the class labels 1, 2, 3 (figure-eight, centre, seam orbit)",
     true, false, false, false, false},
    {"log-omega", nullptr, "Plot against a logarithmic Omega axis", false, true, false, false,
     false},
    {"omega-min", "W", "Left end of the Omega axis, rad/s", false, true, false, false, false},
    {"omega-max", "W", "Right end of the Omega axis, rad/s", false, true, false, false, false},
    {"torque-scale", "KIND", "Im N1 axis: auto (symlog when lobes differ > 30x), linear or symlog",
     false, true, false, false, false},
    {"view", "KIND", "nutation | drift | spinup | compare", false, false, true, false, false},
    {"fps", "F", "Frames per second", false, false, true, false, false},
    {"duration", "S", "Length of the video, s", false, false, true, false, false},
    {"periods", "N", "Physical span in nutation periods (not with --t-end)", false, false, true,
     false, false},
    {"t-end", "T", "spinup view: physical span, s (default: 5 spin-up time constants)", false,
     false, true, false, false},
    {"from", "x,y,z", "Start point of n (body axes)", false, false, true, false, false},
    {"from2", "x,y,z", "compare view: the second start point", false, false, true, false, false},
    {"still", "K", "Write frame K alone as a PNG to -o", false, false, true, false, false},
};

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

class Parser {
 public:
  explicit Parser(const RequestSource& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& name, const std::string& value,
                         const std::string& allowed) const {
    std::string message = source_.where.empty() ? "" : source_.where + ": ";
    message += source_.command_line ? "--" + name + " " + value : "option " + name + " = " + value;
    throw InputError(message + ": allowed: " + allowed);
  }

  // The page that the size, pixel and dpi options make together.
  [[noreturn]] void FailPage(const std::string& page, const std::string& problem,
                             const std::string& allowed) const {
    throw InputError((source_.where.empty() ? "" : source_.where + ": ") + "figure size " + page +
                     ": " + problem + "; allowed: " + allowed);
  }

  double Real(const RequestOption& o, const std::string& allowed) const {
    double value = 0.0;
    const char* end = o.value.data() + o.value.size();
    const auto [ptr, ec] = std::from_chars(o.value.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) Fail(o.name, o.value, allowed);
    return value;
  }

  double Positive(const RequestOption& o, const std::string& allowed) const {
    const double value = Real(o, allowed);
    if (!(value > 0.0)) Fail(o.name, o.value, allowed);
    return value;
  }

  long long Integer(const RequestOption& o, long long minimum, long long maximum) const {
    const std::string allowed =
        "an integer from " + std::to_string(minimum) + " to " + std::to_string(maximum);
    long long value = 0;
    const char* end = o.value.data() + o.value.size();
    const auto [ptr, ec] = std::from_chars(o.value.data(), end, value);
    if (ec != std::errc() || ptr != end || value < minimum || value > maximum)
      Fail(o.name, o.value, allowed);
    return value;
  }

  bool Flag(const RequestOption& o) const {
    if (o.value == "true") return true;
    if (o.value == "false") return false;
    Fail(o.name, o.value, "true or false");
  }

  std::vector<double> List(const RequestOption& o, std::size_t count,
                           const std::string& allowed) const {
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= o.value.size()) {
      std::size_t comma = o.value.find(',', start);
      if (comma == std::string::npos) comma = o.value.size();
      std::string item = o.value.substr(start, comma - start);
      while (!item.empty() && item.front() == ' ') item.erase(item.begin());
      while (!item.empty() && item.back() == ' ') item.pop_back();
      values.push_back(Real({o.name, item}, allowed));
      start = comma + 1;
    }
    if ((count != 0 && values.size() != count) || values.empty()) Fail(o.name, o.value, allowed);
    return values;
  }

  std::string Shown(const std::string& name) const {
    return source_.command_line ? "--" + name : name;
  }

 private:
  const RequestSource& source_;
};

void CheckPage(const Parser& p, const FigureRequest& r) {
  const std::string page =
      Number(r.width_in) + " x " + Number(r.height_in) + " in at " + Number(r.dpi) + " dpi";
  const double w = std::round(r.width_in * r.dpi), h = std::round(r.height_in * r.dpi);
  if (!(w >= 1.0 && h >= 1.0 && w <= kMaxPageSidePx && h <= kMaxPageSidePx)) {
    std::ostringstream problem;
    problem << std::fixed << std::setprecision(0) << "it would be " << w << " x " << h << " px";
    p.FailPage(page, problem.str(), "1 to " + std::to_string(kMaxPageSidePx) + " px each way");
  }
  const render::PixelSize px = RequestPixels(r);
  const render::RenderOptions render = RenderOptionsOf(r);
  // At supersample 1, in bands, with an occluder over the whole target (the most a figure of
  // the page needs before its content is known).
  const double needed =
      static_cast<double>(render::FramebufferBytes(render::BandedLayout(px, render, 1, true))) /
      kMiB;
  if (needed > static_cast<double>(r.max_framebuffer_mib)) {
    std::ostringstream problem, allowed;
    problem << "a figure of " << px.width << " x " << px.height << " px needs " << std::ceil(needed)
            << " MiB of framebuffer memory (4x MSAA, no supersampling), more than the limit of "
            << r.max_framebuffer_mib << " MiB";
    allowed << "a smaller " << p.Shown("size") << "/" << p.Shown("dpi") << " (or "
            << p.Shown("width") << "/" << p.Shown("height")
            << "), or a higher limit: " << p.Shown("max-framebuffer-mib") << " "
            << static_cast<long long>(std::ceil(needed));
    p.FailPage(page, problem.str(), allowed.str());
  }
}

}  // namespace

const char* ToString(FigureCommand command) {
  switch (command) {
    case FigureCommand::kPortrait:
      return "portrait";
    case FigureCommand::kSpinUp:
      return "spinup";
    case FigureCommand::kAnimate:
      return "animate";
    case FigureCommand::kDemo:
      return "demo";
    case FigureCommand::kSweep:
      return "sweep";
  }
  return "?";
}

std::optional<FigureCommand> ParseFigureCommand(std::string_view name) {
  for (FigureCommand c : {FigureCommand::kPortrait, FigureCommand::kSpinUp, FigureCommand::kAnimate,
                          FigureCommand::kDemo})
    if (name == ToString(c)) return c;
  return std::nullopt;
}

bool FigureOptionSpec::TakenBy(FigureCommand command) const {
  switch (command) {
    case FigureCommand::kPortrait:
      return portrait;
    case FigureCommand::kSpinUp:
      return spinup;
    case FigureCommand::kAnimate:
      return animate;
    case FigureCommand::kDemo:
      return demo;
    case FigureCommand::kSweep:
      return sweep;
  }
  return false;
}

std::span<const FigureOptionSpec> FigureOptionSpecs() { return kSpecs; }

FigureRequest DefaultFigureRequest(FigureCommand command) {
  FigureRequest r;
  r.command = command;
  switch (command) {
    case FigureCommand::kPortrait:
      r.azimuth_deg = plot::kPortraitAzimuthDeg;
      r.elevation_deg = plot::kPortraitElevationDeg;
      r.orbits = plot::kFigureOrbitsPerFamily;
      break;
    case FigureCommand::kSpinUp:
      r.height_in = plot::kSpinUpHeightIn;
      break;
    case FigureCommand::kAnimate: {
      const plot::AnimationFigureOptions a;
      r.style = a.style.name;
      r.width_in = a.width_in;
      r.height_in = a.height_in;
      r.dpi = a.dpi;
      r.azimuth_deg = a.azimuth_deg;
      r.elevation_deg = a.elevation_deg;
      break;
    }
    case FigureCommand::kDemo:
      r.dpi = 100.0;
      break;
    case FigureCommand::kSweep:
      r.height_in = plot::kAtlasHeightIn;
      break;
  }
  return r;
}

std::string DefaultText(FigureCommand command, std::string_view option) {
  const FigureRequest d = DefaultFigureRequest(command);
  if (option == "size") return Number(d.width_in) + "x" + Number(d.height_in) + "in";
  if (option == "width" || option == "height") {
    const render::PixelSize px = RequestPixels(d);
    return std::to_string(option == "width" ? px.width : px.height);
  }
  if (option == "dpi") return Number(d.dpi);
  if (option == "style") return figure::ToString(d.style);
  if (option == "camera") return Number(d.azimuth_deg) + "," + Number(d.elevation_deg);
  if (option == "backend") return render::BackendName(d.backend);
  if (option == "max-framebuffer-mib") return std::to_string(d.max_framebuffer_mib);
  if (option == "orbits") return std::to_string(d.orbits);
  if (option == "projection") return ToString(d.projection);
  if (option == "text") return d.latex_text ? "latex" : "embedded";
  if (option == "view") return ToString(d.view);
  if (option == "fps") return std::to_string(d.fps);
  if (option == "duration") return Number(d.duration_s);
  if (option == "periods") return Number(kDefaultPeriods);
  return "";
}

FigureRequest ParseFigureRequest(FigureCommand command, const std::vector<RequestOption>& options,
                                 const RequestSource& source) {
  const Parser p(source);
  std::map<std::string, const RequestOption*> given;
  for (const RequestOption& o : options) {
    const FigureOptionSpec* spec = nullptr;
    for (const FigureOptionSpec& s : kSpecs)
      if (o.name == s.name) spec = &s;
    if (spec == nullptr || !spec->TakenBy(command)) {
      std::string allowed;
      for (const FigureOptionSpec& s : kSpecs)
        if (s.TakenBy(command)) allowed += (allowed.empty() ? "" : ", ") + p.Shown(s.name);
      p.Fail(o.name, o.value,
             std::string("an option of ") + ToString(command) + " figures: " + allowed);
    }
    if (given.contains(o.name)) p.Fail(o.name, o.value, "the option once");
    given[o.name] = &o;
  }
  auto has = [&](const char* name) { return given.contains(name); };
  auto get = [&](const char* name) -> const RequestOption& { return *given.at(name); };
  auto exclusive = [&](const char* a, const char* b) {
    if (has(a) && has(b))
      p.Fail(b, get(b).value, "not together with " + p.Shown(a) + " (they exclude each other)");
  };
  exclusive("size", "width");
  exclusive("size", "height");
  exclusive("orbits", "levels");
  exclusive("periods", "t-end");

  FigureRequest r = DefaultFigureRequest(command);
  if (has("projection")) {
    try {
      r.projection = plot::ParseProjection(get("projection").value);
    } catch (const InputError&) {
      p.Fail("projection", get("projection").value, "orthographic, two-hemispheres, equal-area");
    }
  }
  // Two discs side by side: the default page is twice as wide (7 × 3.5 in, double column).
  FigureRequest d = DefaultFigureRequest(command);
  if (r.projection == plot::Projection::kTwoHemispheres) r.width_in = d.width_in *= 2.0;
  if (has("style")) {
    try {
      r.style = figure::ParseStyleName(get("style").value);
    } catch (const InputError&) {
      p.Fail("style", get("style").value, "paper, color");
    }
  }
  if (has("text")) {
    const std::string& kind = get("text").value;
    if (kind == "latex" || kind == "embedded")
      r.latex_text = kind == "latex";
    else
      p.Fail("text", kind, "embedded, latex");
  }
  if (has("dpi")) r.dpi = p.Positive(get("dpi"), "a positive resolution, e.g. 300 or 600");
  if (has("size")) {
    try {
      const figure::PageSizeIn size = figure::ParsePageSize(get("size").value);
      r.width_in = size.width_in;
      r.height_in = size.height_in;
    } catch (const InputError&) {
      p.Fail("size", get("size").value,
             "a page size such as 3.5in, 7x5in, 89mm, 10cm or 252pt (positive, finite)");
    }
  } else if (has("width") || has("height")) {
    // Without dpi the page keeps its default size in inches along the given side; the other
    // side follows the default aspect ratio.
    const double w =
        has("width") ? static_cast<double>(p.Integer(get("width"), 1, kMaxPageSidePx)) : 0.0;
    const double h =
        has("height") ? static_cast<double>(p.Integer(get("height"), 1, kMaxPageSidePx)) : 0.0;
    if (!has("dpi")) r.dpi = w > 0.0 ? w / d.width_in : h / d.height_in;
    r.width_in = w > 0.0 ? w / r.dpi : d.width_in * (h / r.dpi) / d.height_in;
    r.height_in = h > 0.0 ? h / r.dpi : d.height_in * (w / r.dpi) / d.width_in;
  }
  if (has("camera")) {
    const auto angles = figure::ParseViewAngles(get("camera").value);
    if (!angles)
      p.Fail("camera", get("camera").value,
             "AZ,EL in degrees (azimuth any finite angle, -90 <= elevation <= 90), e.g. 35,22");
    std::tie(r.azimuth_deg, r.elevation_deg) = *angles;
  }
  if (has("backend")) {
    try {
      r.backend = render::ParseBackend(get("backend").value);
    } catch (const InputError&) {
      p.Fail("backend", get("backend").value, "auto, osmesa, egl");
    }
  }
  if (has("max-framebuffer-mib"))
    r.max_framebuffer_mib =
        static_cast<std::size_t>(p.Integer(get("max-framebuffer-mib"), 1, 1 << 20));
  if (has("orbits")) r.orbits = static_cast<int>(p.Integer(get("orbits"), 0, 1000));
  if (has("levels")) r.levels = p.List(get("levels"), 0, "finite levels U1,U2,... (J)");
  if (has("no-legend")) r.legend = !p.Flag(get("no-legend"));
  if (has("no-labels")) r.class_labels = !p.Flag(get("no-labels"));
  if (has("log-omega")) r.log_omega = p.Flag(get("log-omega"));
  if (has("omega-min")) r.omega_min = p.Real(get("omega-min"), "a finite speed, rad/s");
  if (has("omega-max")) r.omega_max = p.Real(get("omega-max"), "a finite speed, rad/s");
  if (has("torque-scale")) {
    const std::string& kind = get("torque-scale").value;
    if (kind == "linear" || kind == "symlog")
      r.symlog_torque = kind == "symlog";
    else if (kind != "auto")
      p.Fail("torque-scale", kind, "auto, linear, symlog");
  }
  if (has("view")) {
    try {
      r.view = ParseAnimationView(get("view").value);
    } catch (const InputError&) {
      p.Fail("view", get("view").value, "nutation, drift, spinup, compare");
    }
  }
  if (has("fps")) r.fps = static_cast<int>(p.Integer(get("fps"), 1, 1000));
  if (has("duration")) r.duration_s = p.Positive(get("duration"), "a length > 0 s");
  if (has("periods")) r.periods = p.Positive(get("periods"), "a number of periods > 0");
  if (has("t-end")) r.t_end = p.Positive(get("t-end"), "a time > 0 s");
  const std::string point = "x,y,z: three finite numbers, not all zero (body axes)";
  auto vector = [&](const char* name) {
    const std::vector<double> v = p.List(get(name), 3, point);
    const Eigen::Vector3d n(v[0], v[1], v[2]);
    if (!(n.norm() > 0.0) || !std::isfinite(n.norm())) p.Fail(name, get(name).value, point);
    return n;
  };
  if (has("from")) r.from = vector("from");
  if (has("from2")) {
    if (r.view != AnimationView::kCompare)
      p.Fail("from2", get("from2").value, "only with " + p.Shown("view") + " compare");
    r.from2 = vector("from2");
  }
  if (has("still")) r.still = static_cast<int>(p.Integer(get("still"), 0, kMaxFrames - 1));
  CheckPage(p, r);
  return r;
}

render::PixelSize RequestPixels(const FigureRequest& request) {
  return render::PagePixels({request.width_in, request.height_in, request.dpi, figure::kWhite});
}

render::RenderOptions RenderOptionsOf(const FigureRequest& request) {
  render::RenderOptions options;
  options.max_framebuffer_mib = request.max_framebuffer_mib;
  if (request.command == FigureCommand::kAnimate) options.supersample = 1;
  return options;
}

std::string FigureRequest::Describe() const {
  const render::PixelSize px = RequestPixels(*this);
  std::ostringstream out;
  out << "style=" << figure::ToString(style) << " size=" << width_in << "x" << height_in
      << "in dpi=" << dpi << " px=" << px.width << "x" << px.height;
  if (command == FigureCommand::kPortrait || command == FigureCommand::kAnimate)
    out << " camera=" << azimuth_deg << "," << elevation_deg;
  if (latex_text) out << " text=latex";
  if (command == FigureCommand::kPortrait) {
    if (levels.empty()) {
      out << " orbits=" << orbits;
    } else {
      out << " levels=";
      for (std::size_t i = 0; i < levels.size(); ++i) out << (i ? "," : "") << levels[i];
    }
    if (projection != plot::Projection::kOrthographic)
      out << " projection=" << ToString(projection);
    if (!legend) out << " legend=off";
    if (!class_labels) out << " labels=off";
  }
  if (command == FigureCommand::kSpinUp) {
    if (log_omega) out << " log-omega";
    if (omega_min) out << " omega-min=" << *omega_min;
    if (omega_max) out << " omega-max=" << *omega_max;
    if (symlog_torque) out << " torque-scale=" << (*symlog_torque ? "symlog" : "linear");
  }
  if (command == FigureCommand::kAnimate) {
    out << " view=" << ToString(view) << " fps=" << fps << " duration=" << duration_s;
    if (periods) out << " periods=" << *periods;
    if (t_end) out << " t-end=" << *t_end;
    auto point = [&](const char* name, const std::optional<Eigen::Vector3d>& v) {
      if (v) out << " " << name << "=" << (*v)[0] << "," << (*v)[1] << "," << (*v)[2];
    };
    point("from", from);
    point("from2", from2);
    if (still) out << " still=" << *still;
  }
  return out.str();
}

}  // namespace gyrophase

namespace gyrophase {

void CheckStill(const FigureRequest& request, int frame_count, const RequestSource& source) {
  if (request.still && *request.still >= frame_count)
    Parser(source).Fail("still", std::to_string(*request.still),
                        "a frame from 0 to " + std::to_string(frame_count - 1));
}

}  // namespace gyrophase
