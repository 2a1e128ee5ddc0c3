// Consumes two image paths and CLI options; produces the metric lines on
// stdout, the optional false-colour error image, and an exit code (0, or 1
// with a one-line message on stderr).
#include "compare/compare_command.hpp"

#include "compare/image_compare.hpp"
#include "image/image_write.hpp"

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
  if (r.flip)
    s << "FLIP: " << *r.flip << "\n";
  out << s.str();
}

} // namespace

int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options, std::ostream& out,
                        std::ostream& err) {
  try {
    if (!(options.threshold >= 0.0))
      throw std::invalid_argument("--threshold must be a number >= 0");
    CompareOptions opts;
    opts.threshold = options.threshold;
    const RgbPair pair = read_rgb_pair(a, b);
    CompareResult r = compare_images(pair.a, pair.b, opts);
    if (options.flip)
      r.flip = flip_mean_error(a, b);
    if (options.diff)
      write_image(*options.diff, error_image(pair.a, pair.b, options.diff_max));
    print_metrics(r, out);
    return 0;
  } catch (const std::exception& e) {
    err << "clraster compare: " << e.what() << "\n";
    return 1;
  }
}

int run_compare_command(const std::string& a, const std::string& b, const CompareCliOptions& options) {
  return run_compare_command(a, b, options, std::cout, std::cerr);
}

} // namespace clr
