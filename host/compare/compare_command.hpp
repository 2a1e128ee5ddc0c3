// `clraster compare A B [--diff out.png] [--threshold t]`: the metrics of
// image_compare.hpp printed one per line, plus an optional false-colour
// error image. The CLI parses arguments and calls run_compare_command.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace clr {

struct CompareCliOptions {
  std::optional<std::filesystem::path> diff; // write the error image here (PNG, EXR, ...)
  double threshold = 1.5 / 255.0;            // per-pixel max-channel error counted as "over"
  double diff_max = 0.1;                     // error shown at the top of the colormap
  bool flip = true;                          // add FLIP when python3 + flip_evaluator exist
};

// Prints to `out`:
//   RMSE: <value>
//   PSNR: <value> dB          ("inf dB" for identical images)
//   max abs: <value>
//   over threshold: <percent>% (<n> of <N> pixels, max-channel error > <t>)
//   SSIM: <value>
//   FLIP: <value>              (only when available)
// and returns 0; on any error prints one line "clraster compare: <reason>"
// to `err` and returns 1 (no diff image is written then).
int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options);
int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options, std::ostream& out,
                        std::ostream& err);

} // namespace clr
