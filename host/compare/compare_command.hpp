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
  std::optional<double> max_over;            // pass/fail bound on share_over (0..1)
  bool flip = true;                          // add FLIP (an error when flip-evaluator is missing)
};

// Prints to `out`:
//   RMSE: <value>
//   PSNR: <value> dB          ("inf dB" for identical images)
//   max abs: <value>
//   over threshold: <percent>% (<n> of <N> pixels, max-channel error > <t>)
//   SSIM: <value>
//   NaN: <n> in A, <m> in B    (values)
//   Inf: <n> in A, <m> in B
//   FLIP: <value>              (unless options.flip is false)
//   result: pass | FAIL (<why>)   (always; the exit code says the same)
// and returns 0, or 3 when either image holds a NaN or Inf or the share over
// threshold exceeds max_over; on any error (unreadable or non-image file,
// sizes differ, FLIP not available) prints one line "clraster compare:
// <reason>" to `err` and returns 1 (no diff image is written then).
int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options);
int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options, std::ostream& out,
                        std::ostream& err);

} // namespace clr
