#include "coverage/spline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace trackcover::sim::coverage_detail {
namespace {

constexpr double kPole = -0.26794919243112270;  // sqrt(3) - 2

// In-place interpolation prefilter of one line with zero values beyond both ends.
void PrefilterLine(double* c, int n, std::ptrdiff_t stride) {
  if (n <= 0) return;
  for (int k = 1; k < n; ++k) c[k * stride] += kPole * c[(k - 1) * stride];
  c[(n - 1) * stride] *= kPole / (kPole * kPole - 1.0);
  for (int k = n - 2; k >= 0; --k) {
    c[k * stride] = kPole * (c[(k + 1) * stride] - c[k * stride]);
  }
  for (int k = 0; k < n; ++k) c[k * stride] *= 6.0;
}

int FloorDiv2(int a) {
  return a >= 0 ? a / 2 : -((-a + 1) / 2);
}

}  // namespace

template <typename T>
void CubicPrefilterInto(const Box<T>& values, const Rect& r, int pad, Box<double>* coef) {
  SubBoxInto(values, Rect{r.x0 - pad, r.y0 - pad, r.x1 + pad, r.y1 + pad}, coef);
  // Only the copied rectangle: values outside r count as zero.
  Box<double>& c = *coef;
  for (int iy = c.iy0; iy < c.iy0 + c.ny; ++iy) {
    double* row = c.Row(iy);
    for (int ix = c.ix0; ix < c.ix0 + c.nx; ++ix) {
      if (iy < r.y0 || iy >= r.y1 || ix < r.x0 || ix >= r.x1) row[ix - c.ix0] = 0.0;
    }
  }
  for (int k = 0; k < c.ny; ++k)
    PrefilterLine(c.v.data() + static_cast<std::size_t>(k) * c.nx, c.nx, 1);
  for (int col = 0; col < c.nx; ++col) PrefilterLine(c.v.data() + col, c.ny, c.nx);
}
template void CubicPrefilterInto(const Box<float>&, const Rect&, int, Box<double>*);
template void CubicPrefilterInto(const Box<double>&, const Rect&, int, Box<double>*);

Box<double> CubicPrefilter(const Box<double>& values, int pad) {
  Box<double> c;
  CubicPrefilterInto(values, Extent(values), pad, &c);
  return c;
}

SplineSample EvalCubicSpline(const Box<double>& coef, double u, double v) {
  SplineSample out;
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int iu = static_cast<int>(fu) - 1;
  const int iv = static_cast<int>(fv) - 1;
  // Outside the coefficient box (with its 3-tap reach) the spline is zero.
  if (iu + 3 < coef.ix0 || iv + 3 < coef.iy0 || iu >= coef.ix0 + coef.nx ||
      iv >= coef.iy0 + coef.ny) {
    return out;
  }
  double wu[4], wv[4], du[4], dv[4];
  CubicWeights(u - fu, wu);
  CubicWeights(v - fv, wv);
  CubicWeightDerivatives(u - fu, du);
  CubicWeightDerivatives(v - fv, dv);
  const bool inside = iu >= coef.ix0 && iv >= coef.iy0 && iu + 3 < coef.ix0 + coef.nx &&
                      iv + 3 < coef.iy0 + coef.ny;
  for (int b = 0; b < 4; ++b) {
    double row_w = 0.0;
    double row_d = 0.0;
    if (inside) {
      const double* row = coef.Row(iv + b) + (iu - coef.ix0);
      for (int a = 0; a < 4; ++a) {
        row_w += wu[a] * row[a];
        row_d += du[a] * row[a];
      }
    } else {
      for (int a = 0; a < 4; ++a) {
        const double c = coef.At(iu + a, iv + b);
        row_w += wu[a] * c;
        row_d += du[a] * c;
      }
    }
    out.value += wv[b] * row_w;
    out.du += wv[b] * row_d;
    out.dv += dv[b] * row_w;
  }
  return out;
}

void UpsampleTwiceInto(const Box<double>& cc, Box<double>* mid_box, Box<double>* out_box) {
  if (cc.Empty()) {
    out_box->Reset(0, 0, 0, 0);
    return;
  }
  // Fine node f = 2i + p (p = 0, 1) sees coarse taps i-1 .. i+2 at fraction p / 2.
  static constexpr double kEven[4] = {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0};
  static constexpr double kOdd[4] = {1.0 / 48.0, 23.0 / 48.0, 23.0 / 48.0, 1.0 / 48.0};
  const int fx0 = 2 * (cc.ix0 - 2) + 1;
  const int fy0 = 2 * (cc.iy0 - 2) + 1;
  const int fnx = 2 * (cc.nx + 3) - 1;
  const int fny = 2 * (cc.ny + 3) - 1;
  // Pass 1: along x, one fine-x row per coarse row.
  Box<double>& mid = *mid_box;
  mid.Reshape(fx0, cc.iy0, fnx, cc.ny);
  for (int r = 0; r < cc.ny; ++r) {
    const double* src = cc.v.data() + static_cast<std::size_t>(r) * cc.nx;
    double* dst = mid.v.data() + static_cast<std::size_t>(r) * fnx;
    for (int k = 0; k < fnx; ++k) {
      const int f = fx0 + k;
      const int i = FloorDiv2(f);
      const double* w = (f - 2 * i) == 0 ? kEven : kOdd;
      double s = 0.0;
      for (int a = 0; a < 4; ++a) {
        const int c = i - 1 + a - cc.ix0;
        if (c >= 0 && c < cc.nx) s += w[a] * src[c];
      }
      dst[k] = s;
    }
  }
  // Pass 2: along y.
  Box<double>& out = *out_box;
  out.Reshape(fx0, fy0, fnx, fny);
  for (int k = 0; k < fny; ++k) {
    const int f = fy0 + k;
    const int i = FloorDiv2(f);
    const double* w = (f - 2 * i) == 0 ? kEven : kOdd;
    double* dst = out.v.data() + static_cast<std::size_t>(k) * fnx;
    bool first = true;  // the first tap in range writes, the others add: no zero-fill needed
    for (int b = 0; b < 4; ++b) {
      const int r = i - 1 + b - cc.iy0;
      if (r < 0 || r >= cc.ny || w[b] == 0.0) continue;
      const double* src = mid.v.data() + static_cast<std::size_t>(r) * fnx;
      const double wb = w[b];
      if (first) {
        for (int x = 0; x < fnx; ++x) dst[x] = wb * src[x];
        first = false;
      } else {
        for (int x = 0; x < fnx; ++x) dst[x] += wb * src[x];
      }
    }
    if (first) std::fill(dst, dst + fnx, 0.0);
  }
}

Box<double> DecimateTwice(const Box<double>& fine) {
  if (fine.Empty()) return Box<double>{};
  const int cx0 = FloorDiv2(fine.ix0 + 1);
  const int cy0 = FloorDiv2(fine.iy0 + 1);
  const int cx1 = FloorDiv2(fine.ix0 + fine.nx - 1) + 1;
  const int cy1 = FloorDiv2(fine.iy0 + fine.ny - 1) + 1;
  Box<double> out = Box<double>::Zeros(cx0, cy0, cx1 - cx0, cy1 - cy0);
  for (int cy = cy0; cy < cy1; ++cy) {
    for (int cx = cx0; cx < cx1; ++cx) out.Row(cy)[cx - cx0] = fine.At(2 * cx, 2 * cy);
  }
  return out;
}

}  // namespace trackcover::sim::coverage_detail
