#include "deck/core/camera_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace deck {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

// Forward-mode dual number with two derivative components (d/dx, d/dy): the distortion is
// written once, as a template, and gives its exact Jacobian.
struct Dual {
  double v = 0, dx = 0, dy = 0;
};
inline Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.dx + b.dx, a.dy + b.dy}; }
inline Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.dx - b.dx, a.dy - b.dy}; }
inline Dual operator*(Dual a, Dual b) {
  return {a.v * b.v, a.dx * b.v + a.v * b.dx, a.dy * b.v + a.v * b.dy};
}
inline Dual operator/(Dual a, Dual b) {
  const double inv = 1.0 / b.v;
  return {a.v * inv, (a.dx - a.v * inv * b.dx) * inv, (a.dy - a.v * inv * b.dy) * inv};
}
inline Dual operator*(double s, Dual a) { return {s * a.v, s * a.dx, s * a.dy}; }
inline Dual operator+(double s, Dual a) { return {s + a.v, a.dx, a.dy}; }
inline Dual Sqrt(Dual a) {
  const double r = std::sqrt(a.v);
  const double d = r > 0 ? 0.5 / r : 0.0;
  return {r, d * a.dx, d * a.dy};
}
inline Dual Atan(Dual a) {
  const double d = 1.0 / (1.0 + a.v * a.v);
  return {std::atan(a.v), d * a.dx, d * a.dy};
}
inline double Sqrt(double a) { return std::sqrt(a); }
inline double Atan(double a) { return std::atan(a); }
inline double Val(double a) { return a; }
inline double Val(Dual a) { return a.v; }

template <typename T>
void DistortT(DistortionModel model, const std::array<double, 8>& k, const T& x, const T& y, T* xd,
              T* yd) {
  switch (model) {
    case DistortionModel::kNone:
      *xd = x;
      *yd = y;
      return;
    case DistortionModel::kPlumbBob:
    case DistortionModel::kRationalPolynomial: {
      // OpenCV order: k1 k2 p1 p2 k3 [k4 k5 k6].
      const T r2 = x * x + y * y;
      const T r4 = r2 * r2, r6 = r4 * r2;
      const T num = 1.0 + (k[0] * r2 + k[1] * r4 + k[4] * r6);
      const T den = 1.0 + (k[5] * r2 + k[6] * r4 + k[7] * r6);
      const T radial = num / den;
      const T xy = x * y;
      *xd = x * radial + (2.0 * k[2]) * xy + k[3] * (r2 + 2.0 * (x * x));
      *yd = y * radial + k[2] * (r2 + 2.0 * (y * y)) + (2.0 * k[3]) * xy;
      return;
    }
    case DistortionModel::kEquidistant: {
      const T r2 = x * x + y * y;
      if (Val(r2) < 1e-24) {  // theta / r -> 1 on the axis
        *xd = x;
        *yd = y;
        return;
      }
      const T r = Sqrt(r2);
      const T th = Atan(r);
      const T t2 = th * th;
      const T t4 = t2 * t2, t6 = t4 * t2, t8 = t4 * t4;
      const T thd = th * (1.0 + (k[0] * t2 + k[1] * t4 + k[2] * t6 + k[3] * t8));
      const T s = thd / r;
      *xd = x * s;
      *yd = y * s;
      return;
    }
  }
  *xd = x;
  *yd = y;
}

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}

}  // namespace

const char* DistortionModelName(DistortionModel m) {
  switch (m) {
    case DistortionModel::kNone:
      return "none";
    case DistortionModel::kPlumbBob:
      return "plumb_bob";
    case DistortionModel::kRationalPolynomial:
      return "rational_polynomial";
    case DistortionModel::kEquidistant:
      return "equidistant";
  }
  return "?";
}

bool ParseDistortionModel(const std::string& name, DistortionModel* out) {
  std::string n;
  for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (n == "none" || n == "pinhole" || n.empty()) {
    *out = DistortionModel::kNone;
  } else if (n == "plumb_bob" || n == "radtan" || n == "radial-tangential" ||
             n == "radial_tangential") {
    *out = DistortionModel::kPlumbBob;
  } else if (n == "rational_polynomial") {
    *out = DistortionModel::kRationalPolynomial;
  } else if (n == "equidistant" || n == "fisheye" || n == "kannala_brandt") {
    *out = DistortionModel::kEquidistant;
  } else {
    return false;
  }
  return true;
}

int DistortionCoefficientCount(DistortionModel m) {
  switch (m) {
    case DistortionModel::kNone:
      return 0;
    case DistortionModel::kPlumbBob:
      return 5;
    case DistortionModel::kRationalPolynomial:
      return 8;
    case DistortionModel::kEquidistant:
      return 4;
  }
  return 0;
}

CameraModel CameraModel::Pinhole(const CameraIntrinsics& K) {
  CameraModel c;
  c.K = K;
  return c;
}

bool CameraModel::HasDistortion() const {
  if (model == DistortionModel::kNone) return false;
  for (double c : coeffs)
    if (c != 0.0) return true;
  // An equidistant lens with zero coefficients still distorts (theta, not tan theta).
  return model == DistortionModel::kEquidistant;
}

void CameraModel::Distort(double x, double y, double* xd, double* yd) const noexcept {
  DistortT<double>(model, coeffs, x, y, xd, yd);
}

void CameraModel::Distort(double x, double y, double* xd, double* yd, double J[4]) const noexcept {
  Dual X{x, 1, 0}, Y{y, 0, 1}, XD, YD;
  DistortT<Dual>(model, coeffs, X, Y, &XD, &YD);
  *xd = XD.v;
  *yd = YD.v;
  J[0] = XD.dx;
  J[1] = XD.dy;
  J[2] = YD.dx;
  J[3] = YD.dy;
}

bool CameraModel::Undistort(double xd, double yd, double* x, double* y) const noexcept {
  if (!std::isfinite(xd) || !std::isfinite(yd)) return false;
  if (model == DistortionModel::kNone) {
    *x = xd;
    *y = yd;
    return true;
  }
  if (model == DistortionModel::kEquidistant) {
    // Radial only: solve theta (1 + k1 t^2 + ...) = r_d for theta in [0, pi/2).
    const double rd = std::sqrt(xd * xd + yd * yd);
    if (rd < 1e-15) {
      *x = xd;
      *y = yd;
      return true;
    }
    const double* k = coeffs.data();
    double th = std::min(rd, kHalfPi - 1e-3);
    bool ok = false;
    for (int it = 0; it < 50; ++it) {
      const double t2 = th * th, t4 = t2 * t2, t6 = t4 * t2, t8 = t4 * t4;
      const double f = th * (1 + k[0] * t2 + k[1] * t4 + k[2] * t6 + k[3] * t8) - rd;
      const double df = 1 + 3 * k[0] * t2 + 5 * k[1] * t4 + 7 * k[2] * t6 + 9 * k[3] * t8;
      if (!(df > 1e-9)) return false;  // past the fold
      double step = f / df;
      th -= step;
      if (th < 0) th = 0.5 * (th + step);  // stay on the forward half-line
      if (std::abs(step) < 1e-14) {
        ok = true;
        break;
      }
    }
    if (!ok || !(th >= 0 && th < kHalfPi - 1e-6)) return false;
    const double s = std::tan(th) / rd;
    *x = xd * s;
    *y = yd * s;
    return std::isfinite(*x) && std::isfinite(*y);
  }
  // Newton on the 2D map, damped so that the residual never grows.
  double ux = xd, uy = yd;
  double px, py, J[4];
  Distort(ux, uy, &px, &py, J);
  double rx = px - xd, ry = py - yd;
  double res = rx * rx + ry * ry;
  for (int it = 0; it < 60; ++it) {
    if (res < 1e-26) break;
    const double det = J[0] * J[3] - J[1] * J[2];
    if (!(std::abs(det) > 1e-12)) return false;
    const double sx = (J[3] * rx - J[1] * ry) / det, sy = (-J[2] * rx + J[0] * ry) / det;
    double lam = 1.0;
    bool improved = false;
    for (int h = 0; h < 30; ++h, lam *= 0.5) {
      const double nx = ux - lam * sx, ny = uy - lam * sy;
      double qx, qy, Jn[4];
      Distort(nx, ny, &qx, &qy, Jn);
      const double ex = qx - xd, ey = qy - yd, r2 = ex * ex + ey * ey;
      if (r2 < res) {
        ux = nx, uy = ny, rx = ex, ry = ey, res = r2;
        for (int j = 0; j < 4; ++j) J[j] = Jn[j];
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  // Converged to a point where the map is locally one-to-one with the right orientation.
  if (!(res < 1e-20) || !(J[0] * J[3] - J[1] * J[2] > 0)) return false;
  *x = ux;
  *y = uy;
  return true;
}

double CameraModel::MaxUndistortedRadius() const noexcept {
  if (!HasDistortion()) return 1e9;
  const double* k = coeffs.data();
  // Radial image r_d(r) along the +x axis (tangential terms are small and left out).
  auto rd = [&](double r) {
    if (model == DistortionModel::kEquidistant) {
      const double th = std::atan(r), t2 = th * th;
      return th * (1 + k[0] * t2 + k[1] * t2 * t2 + k[2] * t2 * t2 * t2 + k[3] * t2 * t2 * t2 * t2);
    }
    const double r2 = r * r;
    return r * (1 + k[0] * r2 + k[1] * r2 * r2 + k[4] * r2 * r2 * r2) /
           (1 + k[5] * r2 + k[6] * r2 * r2 + k[7] * r2 * r2 * r2);
  };
  // Scan on a geometric grid up to r = 1e4 (89.99 deg), then bisect the first decrease.
  double prev_r = 0, prev = 0;
  for (double r = 1e-3; r < 1e4; r *= 1.01) {
    const double v = rd(r);
    if (!(v > prev)) {
      double lo = prev_r, hi = r;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        const double h = 1e-7 * std::max(1.0, m);
        if (rd(m + h) > rd(m))
          lo = m;
        else
          hi = m;
      }
      return lo;
    }
    prev_r = r;
    prev = v;
  }
  return 1e9;
}

void CameraModel::DistortPixel(double uu, double vu, double* u, double* v) const noexcept {
  double xd, yd;
  Distort((uu - K.cx) / K.fx, (vu - K.cy) / K.fy, &xd, &yd);
  *u = K.fx * xd + K.cx;
  *v = K.fy * yd + K.cy;
}

bool CameraModel::UndistortPixel(double u, double v, double* uu, double* vu) const noexcept {
  double x, y;
  if (!Undistort((u - K.cx) / K.fx, (v - K.cy) / K.fy, &x, &y)) return false;
  *uu = K.fx * x + K.cx;
  *vu = K.fy * y + K.cy;
  return true;
}

bool CameraModel::IsValid(std::string* why) const {
  if (!K.IsValid(why)) return false;
  const int n = DistortionCoefficientCount(model);
  char buf[160];
  for (int i = 0; i < 8; ++i) {
    if (!std::isfinite(coeffs[i])) {
      std::snprintf(buf, sizeof(buf), "CameraModel.coeffs[%d] must be finite", i);
      return Fail(why, buf);
    }
    if (i >= n && coeffs[i] != 0.0) {
      std::snprintf(buf, sizeof(buf),
                    "CameraModel.coeffs[%d] must be 0: the %s model takes %d coefficients", i,
                    DistortionModelName(model), n);
      return Fail(why, buf);
    }
  }
  if (!HasDistortion()) return true;
  // The model must be one-to-one over the frame: walk from the principal point to border
  // points in the undistorted plane and require the map's Jacobian to stay orientation
  // preserving until the ray leaves the frame; every border pixel must undistort.
  const int W = K.width, H = K.height;
  const int nb = 64;
  for (int i = 0; i < 4 * nb; ++i) {
    const int side = i / nb;
    const double t = (i % nb + 0.5) / nb;
    double u = 0, v = 0;
    if (side == 0) u = t * (W - 1), v = 0;
    if (side == 1) u = W - 1, v = t * (H - 1);
    if (side == 2) u = (1 - t) * (W - 1), v = H - 1;
    if (side == 3) u = 0, v = (1 - t) * (H - 1);
    if (i % nb == 0) {  // the corners themselves
      u = (side == 1 || side == 2) ? W - 1 : 0;
      v = (side == 2 || side == 3) ? H - 1 : 0;
    }
    double x, y;
    if (!Undistort((u - K.cx) / K.fx, (v - K.cy) / K.fy, &x, &y)) {
      std::snprintf(buf, sizeof(buf),
                    "CameraModel.coeffs: the %s distortion is not invertible at pixel (%.0f, "
                    "%.0f) of the %dx%d frame (past its fold: coefficients too strong for this "
                    "focal length)",
                    DistortionModelName(model), u, v, W, H);
      return Fail(why, buf);
    }
    for (int s = 1; s <= 32; ++s) {
      const double f = s / 32.0;
      double xd, yd, J[4];
      Distort(f * x, f * y, &xd, &yd, J);
      const double det = J[0] * J[3] - J[1] * J[2];
      // Radial derivative along the ray must stay positive too.
      const double rx = x, ry = y, rl = std::hypot(rx, ry);
      const double drad =
          rl > 0 ? ((J[0] * rx + J[1] * ry) * rx + (J[2] * rx + J[3] * ry) * ry) / (rl * rl) : 1.0;
      if (!(det > 0) || !(drad > 0)) {
        std::snprintf(buf, sizeof(buf),
                      "CameraModel.coeffs: the %s distortion folds back inside the %dx%d frame "
                      "(towards pixel (%.0f, %.0f)); not a usable calibration",
                      DistortionModelName(model), W, H, u, v);
        return Fail(why, buf);
      }
    }
  }
  return true;
}

}  // namespace deck
