// Consumes two image paths and CLI options; produces the metric lines on
// stdout, the optional false-colour error image, and an exit code (0 pass,
// 3 fail, or 1 with a one-line message on stderr).
#include "compare/compare_command.hpp"

#include "compare/image_compare.hpp"
#include "image/atomic_file.hpp"
#include "image/image_write.hpp"
#include "image/message_text.hpp"

#include <cmath>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace clr {
namespace {

void print_metrics(const CompareResult& r, std::ostream& out) {
  std::ostringstream s;
  s << std::setprecision(6);
  s << "RMSE: " << r.rmse << "\n";
  if (std::isinf(r.psnr))
    s << "PSNR: inf dB\n";
  else
    s << "PSNR: " << std::fixed << std::setprecision(2) << r.psnr << " dB\n"
      << std::defaultfloat << std::setprecision(6);
  s << "max abs: " << r.max_abs << "\n";
  s << "over threshold: " << std::fixed << std::setprecision(4) << 100.0 * r.share_over << "% (" << r.pixels_over
    << " of " << static_cast<long long>(r.width) * r.height << " pixels, max-channel error > " << std::defaultfloat
    << std::setprecision(6) << r.threshold << ")\n";
  s << "SSIM: " << r.ssim << "\n";
  s << "NaN: " << r.nan_a << " in A, " << r.nan_b << " in B\n";
  s << "Inf: " << r.inf_a << " in A, " << r.inf_b << " in B\n";
  if (r.flip)
    s << "FLIP: " << *r.flip << "\n";
  out << s.str();
}

// Why the pair fails, or "" when it passes.
std::string failure(const CompareResult& r, const CompareCliOptions& options) {
  if (r.has_non_finite())
    return "non-finite values (NaN or Inf)";
  if (options.max_over && r.share_over > *options.max_over) {
    std::ostringstream s;
    s << std::setprecision(6) << r.share_over << " of the pixels over threshold, more than --max-over "
      << *options.max_over;
    return s.str();
  }
  return "";
}

} // namespace

int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options, std::ostream& out,
                        std::ostream& err) {
  try {
    if (!(options.threshold >= 0.0) || !std::isfinite(options.threshold))
      throw std::invalid_argument("--threshold must be a finite number >= 0");
    if (!(options.diff_max > 0.0) || !std::isfinite(options.diff_max))
      throw std::invalid_argument("--diff-max must be a finite number > 0");
    if (options.max_over && !(*options.max_over >= 0.0 && *options.max_over <= 1.0))
      throw std::invalid_argument("--max-over must be a share between 0 and 1");
    if (options.diff) {
      check_image_format(*options.diff);
      refuse_to_overwrite_inputs(*options.diff, {a, b});
    }
    CompareOptions opts;
    opts.threshold = options.threshold;
    const RgbPair pair = read_rgb_pair(a, b);
    CompareResult r = compare_images(pair.a, pair.b, opts);
    if (options.flip)
      r.flip = flip_mean_error(a, b);
    if (options.diff)
      write_image(*options.diff, error_image(pair.a, pair.b, options.diff_max));
    print_metrics(r, out);
    const std::string why = failure(r, options);
    out << "result: " << (why.empty() ? "pass" : "FAIL (" + why + ")") << "\n";
    return why.empty() ? 0 : 3;
  } catch (const std::exception& e) {
    err << "clraster compare: " << shorten_for_message(e.what(), kMaxMessageChars) << "\n";
    return 1;
  }
}

int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options) {
  return run_compare_command(a, b, options, std::cout, std::cerr);
}

} // namespace clr
