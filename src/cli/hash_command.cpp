// gyrophase hash IMAGE.png [...] [--compare [--diff FILE] [--threshold N]] [--max-pixels N]: pixel and
// perceptual hashes of PNG images (src/regress/pixel_hash.h, perceptual_hash.h), and the
// comparison of two images (src/regress/image_comparison.h).

#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/provenance.h"
#include "cli/verbosity.h"
#include "io/atomic_output.h"
#include "io/png.h"
#include "model/error.h"
#include "regress/check_reports.h"
#include "regress/image_comparison.h"
#include "regress/perceptual_hash.h"
#include "regress/pixel_hash.h"

namespace gyrophase::cli {
namespace {

struct HashArguments {
  std::vector<std::string> images;
  bool compare = false;
  std::optional<std::string> diff;
  int threshold = regress::kDefaultDifferenceThreshold;
  std::uint64_t max_pixels = io::kDefaultMaxPngPixels;
  std::optional<std::string> json;
};

nlohmann::ordered_json HashesJson(const std::string& path, const figure::Image& image) {
  const regress::PerceptualHash perceptual = regress::ComputePerceptualHash(image);
  return {{"path", path},
          {"width", image.width},
          {"height", image.height},
          {"pixel_hash", regress::PixelHash(image)},
          {"perceptual_hash", regress::ToHex(perceptual.luma)},
          {"colour_hash", regress::ToHex(perceptual.colour)}};
}

void PrintHashes(const std::string& path, const figure::Image& image) {
  const regress::PerceptualHash perceptual = regress::ComputePerceptualHash(image);
  std::cout << path << ": " << image.width << " x " << image.height << " px\n"
            << "  pixel hash:      " << regress::PixelHash(image) << "\n"
            << "  perceptual hash: " << regress::ToHex(perceptual.luma) << " (luminance DCT)\n"
            << "  colour hash:     " << regress::ToHex(perceptual.colour) << " (R, G, B DCT)\n";
}

void Run(const HashArguments& args) {
  if (args.compare && args.images.size() != 2)
    throw InputError("--compare: " + std::to_string(args.images.size()) +
                     " images given; allowed: exactly two (NEW GOLDEN)");
  if (args.diff && !args.compare) throw InputError("--diff FILE: allowed only with --compare");
  std::optional<AtomicFile> diff_file;  // claimed before the work: a bad path fails fast
  if (args.diff) diff_file.emplace(*args.diff);
  const bool to_stdout = args.json == "-";
  std::vector<figure::Image> images;
  nlohmann::ordered_json json;
  json["images"] = nlohmann::ordered_json::array();
  for (const std::string& path : args.images) {
    images.push_back(io::ReadPng(path, {args.max_pixels}).image);
    if (!to_stdout) PrintHashes(path, images.back());
    json["images"].push_back(HashesJson(path, images.back()));
  }
  std::optional<regress::ImageComparison> compared;
  if (args.compare) {
    compared = regress::CompareImages(images[0], images[1], {args.threshold});
    json["comparison"] = regress::ComparisonJson(*compared);
  }
  if (args.json) {
    json["provenance"] = {{"gyrophase", GYROPHASE_VERSION},
                          {"command_line", CommandLine()},
                          {"units",
                           {{"width", "px"},
                            {"height", "px"},
                            {"threshold", "levels of 255"},
                            {"max_difference", "levels of 255"},
                            {"luma_distance", "bits of 256"},
                            {"colour_distance", "bits of 768"}}}};
    WriteTextOutput(*args.json, json.dump(2) + "\n");
  }
  if (!args.compare) return;
  const regress::ImageComparison& comparison = *compared;
  if (!to_stdout)
    std::cout << "comparison of " << args.images[0] << " (new) with " << args.images[1]
              << " (golden):\n"
              << regress::Describe(comparison);
  if (diff_file && !comparison.pixels_compared) {
    Warnings() << "gyrophase: note: no diff image " << *args.diff
               << ": the images have different sizes and neither contains the other\n";
  } else if (diff_file) {
    const std::vector<std::uint8_t> png =
        io::EncodePng(regress::DiffImage(images[0], images[1], comparison), {});
    diff_file->Write({reinterpret_cast<const char*>(png.data()), png.size()});
    diff_file->Commit();
  }
  // Different pixels: exit status 1, as `gyrophase check` and cmp(1) do. The output is complete.
  if (!comparison.pixels_equal) throw ExitStatus(1);
}

}  // namespace

void RegisterHashCommand(CLI::App& app) {
  auto args = std::make_shared<HashArguments>();
  CLI::App* cmd = app.add_subcommand(
      "hash",
      "Pixel hash (SHA-256 of the decoded RGBA8 pixels: independent of the PNG encoding and "
      "metadata) and perceptual hashes (256-bit DCT, luminance and R, G, B) of PNG images. With "
      "--compare NEW GOLDEN: the differences; exit status 1 when the pixels differ.");
  cmd->add_option("images", args->images, "PNG files")->required();
  cmd->add_flag("--compare", args->compare,
                "Compare two images: pixel hashes, perceptual distance, changed pixels, the "
                "largest difference and the bounding box of the change");
  cmd->add_option("--diff", args->diff,
                  "With --compare: write the diff image (changes highlighted over a faded copy)");
  cmd->add_option("--threshold", args->threshold,
                  "With --compare: count pixels whose difference exceeds this many levels of 255")
      ->check(CLI::Range(0, 254))
      ->capture_default_str();
  cmd->add_option("--json", args->json,
                  "Also write the hashes (and the comparison) as JSON to FILE ('-': stdout, "
                  "instead of the text)");
  cmd->add_option("--max-pixels", args->max_pixels,
                  "Refuse (exit 2) a PNG whose declared width x height exceeds N pixels, before "
                  "decoding it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([args] { Run(*args); });
}

}  // namespace gyrophase::cli
