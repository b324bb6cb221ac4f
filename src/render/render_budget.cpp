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
  } else if (options.band_mib == 0) {
    message << "render option band_mib is 0; it must be positive";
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

bool HasMeshes(const figure::Figure& figure) {
  return std::any_of(figure.items.begin(), figure.items.end(), [](const figure::Item& item) {
    return std::holds_alternative<figure::Mesh>(item);
  });
}

int ChooseSupersample(const figure::Figure& figure, const RenderOptions& options, PixelSize size,
                      bool occluder) {
  const std::size_t limit = LimitBytes(options);
  const auto bytes = [&](int f) {
    return FramebufferBytes(BandedLayout(size, options, f, occluder));
  };
  int factor = options.supersample;
  if (factor == 0) {
    const double thinnest = ThinnestStrokePx(figure);
    factor = std::isfinite(thinnest)
                 ? std::clamp(static_cast<int>(std::ceil(kAutoSupersampleStrokePx / thinnest)), 1,
                              kMaxSupersample)
                 : 1;
    while (factor > 1 && bytes(factor) > limit) --factor;
  }
  const std::size_t needed = bytes(factor);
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
      << " max_framebuffer_mib=" << max_framebuffer_mib << " band_mib=" << band_mib;
  return out.str();
}

PixelSize PagePixels(const figure::Page& page) {
  return {static_cast<int>(std::lround(page.width_in * page.dpi)),
          static_cast<int>(std::lround(page.height_in * page.dpi))};
}

FramebufferLayout BandedLayout(PixelSize page, const RenderOptions& options, int factor,
                               bool occluder) {
  return {page,   options.msaa_samples,
          factor, BandRows(page, options.msaa_samples, factor, options.band_mib),
          false,  occluder};
}

int BandRows(PixelSize page, int samples, int factor, std::size_t band_mib) {
  const auto row = static_cast<std::size_t>(page.width) * static_cast<std::size_t>(factor) *
                   static_cast<std::size_t>(samples) * 8;
  const int height = page.height * factor;
  const std::size_t budget = band_mib * static_cast<std::size_t>(kMiB);
  if (row * static_cast<std::size_t>(height) <= budget) return height;
  const std::size_t rows =
      budget / row / static_cast<std::size_t>(factor) * static_cast<std::size_t>(factor);
  return static_cast<int>(std::max(rows, static_cast<std::size_t>(factor)));
}

std::size_t FramebufferBytes(const FramebufferLayout& layout) {
  const auto z = [](int v) { return static_cast<std::size_t>(v); };
  const std::size_t f = z(layout.factor);
  const std::size_t band = z(layout.target_width()) * z(layout.band_rows);
  const std::size_t target = z(layout.target_width()) * z(layout.target_height());
  const std::size_t page = z(layout.page.width) * z(layout.page.height);
  const std::size_t pairs = layout.static_layer ? 2 : 1;
  return band * (8 * z(layout.samples) * pairs + 4) + 4 * (layout.occluder ? target : 1) +
         4 * band / (f * f) * (f > 1 ? 2 : 1) + 4 * page;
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
  plan.occluder = HasMeshes(figure);
  plan.supersample = ChooseSupersample(figure, options, plan.page, plan.occluder);
  plan.band_rows = plan.page.height * plan.supersample;  // one band
  FramebufferLayout layered = plan.Layout(options.msaa_samples);
  layered.static_layer = true;
  plan.static_layer =
      figure.static_layer.key != 0 && FramebufferBytes(layered) <= LimitBytes(options);
  if (!plan.static_layer)
    plan.band_rows = BandRows(plan.page, options.msaa_samples, plan.supersample, options.band_mib);
  return plan;
}

}  // namespace gyrophase::render
