#include "render/render_budget.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <variant>

#include "model/error.h"

namespace gyrophase::render {
namespace {

constexpr double kMiB = 1024.0 * 1024.0;

void ValidateOptions(const RenderOptions& options) {
  std::ostringstream message;
  if (options.msaa_samples != 1 && options.msaa_samples != 2 && options.msaa_samples != 4) {
    message << "render option msaa_samples is " << options.msaa_samples << "; use 1, 2 or 4";
  } else if (options.supersample < 0 || options.supersample > kMaxSupersample) {
    message << "render option supersample is " << options.supersample << "; use 0 (auto) or 1.."
            << kMaxSupersample;
  } else if (options.max_framebuffer_mib == 0) {
    message << "render option max_framebuffer_mib is 0; it must be positive";
  } else {
    return;
  }
  throw InputError(message.str());
}

void ValidatePage(const figure::Page& page, PixelSize size) {
  if (size.width >= 1 && size.height >= 1) return;
  std::ostringstream message;
  message << "the page is " << size.width << " x " << size.height << " px (" << page.width_in
          << " x " << page.height_in << " in at " << page.dpi
          << " dpi); it must be at least 1 px each way";
  throw InputError(message.str());
}

std::size_t LimitBytes(const RenderOptions& options) {
  return options.max_framebuffer_mib * static_cast<std::size_t>(kMiB);
}

int ChooseSupersample(const figure::Figure& figure, const RenderOptions& options, PixelSize size) {
  const std::size_t limit = LimitBytes(options);
  int factor = options.supersample;
  if (factor == 0) {
    const double thinnest = ThinnestStrokePx(figure);
    factor = std::isfinite(thinnest)
                 ? std::clamp(static_cast<int>(std::ceil(kAutoSupersampleStrokePx / thinnest)), 1,
                              kMaxSupersample)
                 : 1;
    while (factor > 1 && FramebufferBytes(size, options.msaa_samples, factor) > limit) --factor;
  }
  const std::size_t needed = FramebufferBytes(size, options.msaa_samples, factor);
  if (needed > limit) {
    std::ostringstream message;
    message << "a figure of " << size.width << " x " << size.height << " px ("
            << figure.page.width_in << " x " << figure.page.height_in << " in at "
            << figure.page.dpi << " dpi) needs " << std::ceil(needed / kMiB)
            << " MiB of framebuffers (msaa " << options.msaa_samples << ", supersample " << factor
            << "), more than the limit of " << options.max_framebuffer_mib
            << " MiB; lower the size, the dpi or the supersampling, or raise the limit "
               "(RenderOptions::max_framebuffer_mib)";
    throw InputError(message.str());
  }
  return factor;
}

}  // namespace

std::string RenderOptions::Describe() const {
  std::ostringstream out;
  out << "msaa=" << msaa_samples
      << " supersample=" << (supersample == 0 ? std::string("auto") : std::to_string(supersample))
      << " max_framebuffer_mib=" << max_framebuffer_mib;
  return out.str();
}

PixelSize PagePixels(const figure::Page& page) {
  return {static_cast<int>(std::lround(page.width_in * page.dpi)),
          static_cast<int>(std::lround(page.height_in * page.dpi))};
}

std::size_t FramebufferBytes(PixelSize size, int msaa_samples, int supersample, bool static_layer) {
  const auto page = static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
  const std::size_t target = page * static_cast<std::size_t>(supersample * supersample);
  const std::size_t msaa_pairs = static_layer ? 2 : 1;
  return target * (8 * msaa_pairs * static_cast<std::size_t>(msaa_samples) + 8) +
         page * (supersample > 1 ? 12 : 8);
}

double ThinnestStrokePx(const figure::Figure& figure) {
  double thinnest = INFINITY;
  auto consider = [&](double width_pt) {
    if (width_pt > 0.0) thinnest = std::min(thinnest, width_pt * figure.page.PixelsPerPoint());
  };
  for (const figure::Item& item : figure.items) {
    if (const auto* line = std::get_if<figure::Polyline>(&item)) {
      consider(line->stroke.width_pt);
      if (line->behind) consider(line->behind->width_pt);
    } else if (const auto* sphere = std::get_if<figure::Sphere>(&item)) {
      if (sphere->outline) consider(sphere->outline->width_pt);
    } else if (const auto* markers = std::get_if<figure::MarkerSet>(&item)) {
      consider(markers->style.edge_width_pt);
    }
  }
  return thinnest;
}

RenderPlan PlanRender(const figure::Figure& figure, const RenderOptions& options) {
  ValidateOptions(options);
  RenderPlan plan;
  plan.page = PagePixels(figure.page);
  ValidatePage(figure.page, plan.page);
  plan.supersample = ChooseSupersample(figure, options, plan.page);
  plan.static_layer = figure.static_layer.key != 0 &&
                      FramebufferBytes(plan.page, options.msaa_samples, plan.supersample, true) <=
                          LimitBytes(options);
  return plan;
}

}  // namespace gyrophase::render
