// Consumes two images; produces mean SSIM on clamped Rec. 709 luminance with
// an 11x11 Gaussian window (sigma 1.5) over the valid window positions, the
// formulation of Wang et al. 2004 (see image_compare.hpp for the details).
#include "compare/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace clr {
namespace {

constexpr int kWindow = 11;
constexpr double kSigma = 1.5;
constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03; // (K L)^2 with L = 1

std::vector<double> luminance(const FloatImage& img) {
  std::vector<double> y(img.pixel_count());
  for (std::size_t i = 0; i < y.size(); ++i) {
    const float* p = &img.pixels[i * static_cast<std::size_t>(img.channels)];
    const double v = img.channels >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : double(p[0]);
    y[i] = std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0);
  }
  return y;
}

double ssim_from_moments(double ma, double mb, double va, double vb, double cov) {
  return ((2 * ma * mb + kC1) * (2 * cov + kC2)) / ((ma * ma + mb * mb + kC1) * (va + vb + kC2));
}

// One window over the whole image, uniform weights (images under 11 pixels).
double global_ssim(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double va = 0, vb = 0, cov = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    va += (a[i] - ma) * (a[i] - ma);
    vb += (b[i] - mb) * (b[i] - mb);
    cov += (a[i] - ma) * (b[i] - mb);
  }
  return ssim_from_moments(ma, mb, va / n, vb / n, cov / n);
}

std::vector<double> gaussian_kernel() {
  std::vector<double> k(kWindow);
  double sum = 0;
  for (int i = 0; i < kWindow; ++i) {
    const double x = i - kWindow / 2;
    k[static_cast<std::size_t>(i)] = std::exp(-x * x / (2 * kSigma * kSigma));
    sum += k[static_cast<std::size_t>(i)];
  }
  for (double& v : k)
    v /= sum;
  return k;
}

// Separable "valid" Gaussian filter: (w - 10) x (h - 10) outputs.
std::vector<double> filter_valid(const std::vector<double>& in, int w, int h, const std::vector<double>& k) {
  const int ow = w - kWindow + 1, oh = h - kWindow + 1;
  std::vector<double> rows(static_cast<std::size_t>(ow) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int i = 0; i < kWindow; ++i)
        s += k[i] * in[static_cast<std::size_t>(y) * w + x + i];
      rows[static_cast<std::size_t>(y) * ow + x] = s;
    }
  std::vector<double> out(static_cast<std::size_t>(ow) * oh);
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int i = 0; i < kWindow; ++i)
        s += k[i] * rows[static_cast<std::size_t>(y + i) * ow + x];
      out[static_cast<std::size_t>(y) * ow + x] = s;
    }
  return out;
}

} // namespace

double ssim_luminance(const FloatImage& a, const FloatImage& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw std::invalid_argument("SSIM: image sizes differ");
  if (a.pixel_count() == 0)
    return 1.0;
  const std::vector<double> la = luminance(a), lb = luminance(b);
  if (a.width < kWindow || a.height < kWindow)
    return global_ssim(la, lb);
  std::vector<double> aa(la.size()), bb(la.size()), ab(la.size());
  for (std::size_t i = 0; i < la.size(); ++i) {
    aa[i] = la[i] * la[i];
    bb[i] = lb[i] * lb[i];
    ab[i] = la[i] * lb[i];
  }
  const std::vector<double> k = gaussian_kernel();
  const int w = a.width, h = a.height;
  const auto ma = filter_valid(la, w, h, k), mb = filter_valid(lb, w, h, k);
  const auto saa = filter_valid(aa, w, h, k), sbb = filter_valid(bb, w, h, k), sab = filter_valid(ab, w, h, k);
  double sum = 0;
  for (std::size_t i = 0; i < ma.size(); ++i)
    sum += ssim_from_moments(ma[i], mb[i], saa[i] - ma[i] * ma[i], sbb[i] - mb[i] * mb[i], sab[i] - ma[i] * mb[i]);
  return sum / static_cast<double>(ma.size());
}

} // namespace clr
