#include "deck/refine/ellipse_refiner.hpp"

#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "refine/point_distance_cost.hpp"

namespace deck {
namespace {

constexpr double kPi = 3.14159265358979323846;

using refine_internal::PointDistanceCost;

bool Fail(std::string* why, const char* msg) {
  if (why != nullptr) *why = msg;
  return false;
}

// Bilinear sample; the caller guarantees 0 <= x < w-1, 0 <= y < h-1.
inline double Bilinear(const ImageView& img, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const std::uint8_t* r0 = img.row(y0) + x0;
  const std::uint8_t* r1 = img.row(y0 + 1) + x0;
  const double top = r0[0] + fx * (r0[1] - r0[0]);
  const double bot = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bot - top);
}

inline bool InsideForBilinear(const ImageView& img, double x, double y, double margin) {
  return x >= margin && y >= margin && x < img.width - 1 - margin && y < img.height - 1 - margin;
}

// True when `next` differs from `prev` by at most `band` px in centre and in each semi-axis
// (canonical forms, so that a and b are compared like for like).
bool WithinBand(const Ellipse& prev, const Ellipse& next, double band) {
  const Ellipse p = prev.Canonical(), q = next.Canonical();
  return std::hypot(q.cx - p.cx, q.cy - p.cy) <= band && std::abs(q.a - p.a) <= band &&
         std::abs(q.b - p.b) <= band;
}

}  // namespace

bool EllipseRefinerParams::IsValid(std::string* why) const {
  if (!(loss_scale_px > 0) || !std::isfinite(loss_scale_px))
    return Fail(why, "loss_scale_px must be finite and > 0");
  if (max_iterations < 1 || max_iterations > 1000)
    return Fail(why, "max_iterations must be in [1, 1000]");
  if (min_points < 5 || min_points > 100000) return Fail(why, "min_points must be in [5, 100000]");
  if (!(min_semi_axis_px > 0) || !std::isfinite(min_semi_axis_px))
    return Fail(why, "min_semi_axis_px must be finite and > 0");
  if (!(search_band_px > 0) || !(search_band_px <= 100))
    return Fail(why, "search_band_px must be in (0, 100]");
  if (!(search_band_frac >= 0) || !(search_band_frac <= 0.5))
    return Fail(why, "search_band_frac must be in [0, 0.5]");
  if (!(refine_band_px > 0) || !(refine_band_px <= 100))
    return Fail(why, "refine_band_px must be in (0, 100]");
  if (passes < 1 || passes > 5) return Fail(why, "passes must be in [1, 5]");
  if (num_normals < 8 || num_normals > 4096) return Fail(why, "num_normals must be in [8, 4096]");
  if (!(profile_step_px >= 0.1) || !(profile_step_px <= 2.0))
    return Fail(why, "profile_step_px must be in [0.1, 2]");
  if (!(min_gradient >= 0) || !std::isfinite(min_gradient))
    return Fail(why, "min_gradient must be finite and >= 0");
  if (!(max_normal_angle_deg > 0) || !(max_normal_angle_deg <= 90))
    return Fail(why, "max_normal_angle_deg must be in (0, 90]");
  if (polarity != EdgePolarity::kDarkInside && polarity != EdgePolarity::kBrightInside &&
      polarity != EdgePolarity::kAny)
    return Fail(why, "polarity is not an EdgePolarity value");
  if (loss != RobustLoss::kNone && loss != RobustLoss::kHuber && loss != RobustLoss::kCauchy)
    return Fail(why, "loss is not a RobustLoss value");
  return true;
}

std::string RefineSummary::BriefReport() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "refine %s: points %d/%d, passes %d, iterations %d, cost %.4g -> %.4g, "
                "rms %.3f px",
                usable ? "usable" : "NOT usable", points_used, points_found, passes, iterations,
                initial_cost, final_cost, rms_px);
  std::string s(buf);
  if (!message.empty()) s += " (" + message + ")";
  return s;
}

double SignedDistanceToEllipse(const Ellipse& e, double x, double y, double* t_foot) {
  const double p[5] = {e.cx, e.cy, e.a, e.b, e.theta_rad};
  return refine_internal::SignedDistance(p, x, y, t_foot);
}

struct EllipseRefiner::Impl {
  EllipseRefinerParams params;
  bool params_ok = false;
  std::string params_why;

  // The preconditions shared by both entry points; on failure says why in s->message.
  bool CheckCall(const Ellipse& init, Ellipse* out, RefineSummary* s) const {
    if (out != nullptr) *out = init;
    if (out == nullptr) {
      s->message = "out is null";
      return false;
    }
    if (!params_ok) {
      s->message = "invalid params: " + params_why;
      return false;
    }
    if (!init.IsValid()) {
      s->message = "initial ellipse is not valid";
      return false;
    }
    return true;
  }

  std::unique_ptr<ceres::LossFunction> loss;  // null for kNone; shared by all residual blocks
  std::vector<std::unique_ptr<PointDistanceCost>> costs;  // pool, grows to the largest frame
  std::vector<double> points;                             // x0, y0, x1, y1, ...
  std::vector<double> profile;                            // one normal's intensity profile
  ceres::Solver::Options solver_options;
  std::unique_ptr<ceres::Problem> problem;  // persistent, see EnsureBlocks
  int num_blocks = 0;                       // residual blocks in `problem`
  double p_[5] = {0, 0, 1, 1, 0};           // the parameter block {cx, cy, a, b, theta}
  ceres::Solver::Summary ceres_summary;

  explicit Impl(const EllipseRefinerParams& p) : params(p) {
    params_ok = params.IsValid(&params_why);
    if (params_ok) {
      switch (params.loss) {
        case RobustLoss::kNone:
          break;
        case RobustLoss::kHuber:
          loss = std::make_unique<ceres::HuberLoss>(params.loss_scale_px);
          break;
        case RobustLoss::kCauchy:
          loss = std::make_unique<ceres::CauchyLoss>(params.loss_scale_px);
          break;
      }
    }
    solver_options.linear_solver_type = ceres::DENSE_QR;
    solver_options.num_threads = 1;
    solver_options.max_num_iterations = params.max_iterations;
    solver_options.logging_type = ceres::SILENT;
    solver_options.minimizer_progress_to_stdout = false;
    solver_options.function_tolerance = 1e-7;
    solver_options.gradient_tolerance = 1e-10;
    solver_options.parameter_tolerance = 1e-8;
    const int max_profile =
        static_cast<int>(std::ceil(2.0 * params.search_band_px / params.profile_step_px)) + 3;
    profile.reserve(static_cast<std::size_t>(std::max(max_profile, 8)));
    points.reserve(2 * static_cast<std::size_t>(std::max(params.num_normals, 8)));
    costs.reserve(static_cast<std::size_t>(std::max(params.num_normals, 8)));
    if (params_ok) EnsureBlocks(params.num_normals);
  }

  // The ceres::Problem lives as long as the refiner: one residual block per cost in the pool,
  // all on p_. Blocks beyond this frame's points are switched off (zero residual) rather than
  // removed, so that a warm refiner adds no residual blocks (and their allocations) per frame.
  void EnsureBlocks(int n) {
    if (problem == nullptr) {
      ceres::Problem::Options popt;  // the refiner owns the cost and loss functions
      popt.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
      popt.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
      popt.enable_fast_removal = false;
      popt.disable_all_safety_checks = true;  // every block is built here, on one parameter block
      problem = std::make_unique<ceres::Problem>(popt);
    }
    while (static_cast<int>(costs.size()) < n)
      costs.push_back(std::make_unique<PointDistanceCost>());
    for (; num_blocks < n; ++num_blocks) {
      costs[num_blocks]->SetMinSemiAxis(params.min_semi_axis_px);
      problem->AddResidualBlock(costs[num_blocks].get(), loss.get(), p_);
    }
  }

  // Runs one Ceres solve on points[0 .. 2n). Writes *out (canonical) and summary fields.
  bool Solve(const Ellipse& init, int n, Ellipse* out, RefineSummary* s) {
    s->points_used = n;
    if (n < params.min_points) {
      s->message = "too few points";
      return false;
    }
    EnsureBlocks(n);
    double* p = p_;
    p[0] = init.cx;
    p[1] = init.cy;
    p[2] = init.a;
    p[3] = init.b;
    p[4] = init.theta_rad;
    for (int i = 0; i < num_blocks; ++i) {
      if (i < n) costs[i]->SetPoint(points[2 * i], points[2 * i + 1]);
      costs[i]->SetActive(i < n);
    }

    ceres::Solver::Summary& cs = ceres_summary;
    ceres::Solve(solver_options, problem.get(), &cs);
    s->iterations += std::max(0, static_cast<int>(cs.iterations.size()) - 1);
    s->initial_cost = cs.initial_cost;
    s->final_cost = cs.final_cost;
    s->passes += 1;
    if (!cs.IsSolutionUsable()) {
      s->message = cs.message;
      return false;
    }
    Ellipse e{p[0], p[1], p[2], p[3], p[4]};
    if (!e.IsValid()) {
      s->message = "refined ellipse is not valid";
      return false;
    }
    double ss = 0;
    const double ct = std::cos(p[4]), st = std::sin(p[4]);
    for (int i = 0; i < n; ++i) {  // warm-started from the last evaluation's foot points
      const double d = costs[i]->Distance(p, ct, st);
      ss += d * d;
    }
    s->rms_px = std::sqrt(ss / n);
    s->message.clear();
    *out = e.Canonical();
    return true;
  }

  // Keeps only the finite points of xy into `points`; returns their count.
  int CopyFinite(const double* xy, int n) {
    points.clear();
    for (int i = 0; i < n; ++i) {
      const double x = xy[2 * i], y = xy[2 * i + 1];
      if (std::isfinite(x) && std::isfinite(y)) {
        points.push_back(x);
        points.push_back(y);
      }
    }
    return static_cast<int>(points.size() / 2);
  }

  // Searches the edge along `num_normals` normals of `e` within +-band; fills `points`.
  int CollectEdgePoints(const ImageView& img, const Ellipse& e, double band) {
    points.clear();
    const double step = params.profile_step_px;
    const int half = static_cast<int>(std::ceil(band / step));
    const int m = 2 * half + 3;  // one extra sample each side for the central difference
    profile.resize(static_cast<std::size_t>(m));
    const double cos_max = std::cos(params.max_normal_angle_deg * kPi / 180.0);
    const double pol = params.polarity == EdgePolarity::kBrightInside ? -1.0 : 1.0;
    const bool any = params.polarity == EdgePolarity::kAny;
    const double ct = std::cos(e.theta_rad), st = std::sin(e.theta_rad);

    for (int k = 0; k < params.num_normals; ++k) {
      const double t = 2.0 * kPi * k / params.num_normals;
      const double c = std::cos(t), s = std::sin(t);
      const double px = e.cx + ct * e.a * c - st * e.b * s;
      const double py = e.cy + st * e.a * c + ct * e.b * s;
      double nu = e.b * c, nv = e.a * s;
      const double nn = std::sqrt(nu * nu + nv * nv);
      if (!(nn > 0)) continue;
      nu /= nn;
      nv /= nn;
      const double nx = ct * nu - st * nv, ny = st * nu + ct * nv;

      // Profile samples j = 0..m-1 at offset (j - half - 1) * step. Samples outside the image
      // mark the valid range [lo, hi]; the ellipse may be cut by the border.
      int lo = -1, hi = -1;
      for (int j = 0; j < m; ++j) {
        const double off = (j - half - 1) * step;
        const double x = px + off * nx, y = py + off * ny;
        if (InsideForBilinear(img, x, y, 1.0)) {
          profile[j] = Bilinear(img, x, y);
          if (lo < 0) lo = j;
          hi = j;
        } else if (lo >= 0) {
          break;  // left the image after entering it: keep the first contiguous run
        }
      }
      if (lo < 0 || hi - lo < 4) continue;

      // Polarity-signed derivative, peak search over lo+1 .. hi-1.
      int best = -1;
      double best_score = -1e300;
      auto score = [&](int j) {
        const double d = (profile[j + 1] - profile[j - 1]) / (2.0 * step);
        return any ? std::abs(d) : pol * d;
      };
      for (int j = lo + 1; j <= hi - 1; ++j) {
        const double sc = score(j);
        if (sc > best_score) {
          best_score = sc;
          best = j;
        }
      }
      // The peak needs a neighbour on both sides for the parabola.
      if (best <= lo + 1 || best >= hi - 1) continue;
      if (best_score < params.min_gradient) continue;
      const double sm = score(best - 1), s0 = best_score, sp = score(best + 1);
      const double denom = sm - 2.0 * s0 + sp;
      if (!(denom < 0)) continue;
      double delta = 0.5 * (sm - sp) / denom;
      if (delta > 0.5) delta = 0.5;
      if (delta < -0.5) delta = -0.5;
      const double off = (best - half - 1 + delta) * step;
      const double ex = px + off * nx, ey = py + off * ny;

      // Gradient direction check at the edge point (central differences, 1 px).
      if (!InsideForBilinear(img, ex, ey, 1.0)) continue;
      const double gx = 0.5 * (Bilinear(img, ex + 1.0, ey) - Bilinear(img, ex - 1.0, ey));
      const double gy = 0.5 * (Bilinear(img, ex, ey + 1.0) - Bilinear(img, ex, ey - 1.0));
      const double gm = std::sqrt(gx * gx + gy * gy);
      if (!(gm > 0)) continue;
      double cosang = (gx * nx + gy * ny) / gm;
      if (any)
        cosang = std::abs(cosang);
      else
        cosang *= pol;
      if (cosang < cos_max) continue;

      points.push_back(ex);
      points.push_back(ey);
    }
    return static_cast<int>(points.size() / 2);
  }
};

EllipseRefiner::EllipseRefiner(const EllipseRefinerParams& params)
    : impl_(std::make_unique<Impl>(params)) {}
EllipseRefiner::~EllipseRefiner() = default;
EllipseRefiner::EllipseRefiner(EllipseRefiner&&) noexcept = default;
EllipseRefiner& EllipseRefiner::operator=(EllipseRefiner&&) noexcept = default;

const EllipseRefinerParams& EllipseRefiner::params() const { return impl_->params; }
const double* EllipseRefiner::last_points() const { return impl_->points.data(); }
int EllipseRefiner::last_num_points() const { return static_cast<int>(impl_->points.size() / 2); }

bool EllipseRefiner::Refine(const Ellipse& init, const double* xy, int n, Ellipse* out,
                            RefineSummary* summary) noexcept {
  RefineSummary local;
  RefineSummary& s = summary != nullptr ? *summary : local;
  s = RefineSummary();
  try {
    if (!impl_->CheckCall(init, out, &s)) return false;
    if (xy == nullptr || n <= 0) {
      s.message = "no points";
      return false;
    }
    s.points_found = n;
    const int m = impl_->CopyFinite(xy, n);
    s.usable = impl_->Solve(init, m, out, &s);
    if (!s.usable) *out = init;
    return s.usable;
  } catch (const std::exception& ex) {
    s.usable = false;
    s.message = ex.what();
  } catch (...) {
    s.usable = false;
    s.message = "unknown exception";
  }
  if (out != nullptr) *out = init;
  return false;
}

bool EllipseRefiner::RefineOnImage(const ImageView& img, const Ellipse& init, Ellipse* out,
                                   RefineSummary* summary) noexcept {
  RefineSummary local;
  RefineSummary& s = summary != nullptr ? *summary : local;
  s = RefineSummary();
  try {
    if (!impl_->CheckCall(init, out, &s)) return false;
    if (img.empty() || img.width < 4 || img.height < 4) {
      s.message = "empty image";
      return false;
    }
    Ellipse current = init;
    for (int pass = 0; pass < impl_->params.passes; ++pass) {
      // The band never reaches past half the smaller semi-axis (the far side of the centre).
      const EllipseRefinerParams& p = impl_->params;
      const double wanted =
          pass == 0 ? p.search_band_px + p.search_band_frac * std::max(current.a, current.b)
                    : p.refine_band_px;
      const double band = std::max(1.0, std::min(wanted, 0.5 * std::min(current.a, current.b)));
      const int n = impl_->CollectEdgePoints(img, current, band);
      s.points_found = n;
      Ellipse next;
      bool ok = impl_->Solve(current, n, &next, &s);
      if (ok && !WithinBand(current, next, band)) {
        // The points were searched only within the band: a result outside it was pulled by
        // something else (clutter, a wrong edge), not by the ellipse the band was built on.
        s.message = "refined ellipse left the search band";
        ok = false;
      }
      if (!ok) {
        // A later pass that fails keeps the earlier pass's result.
        s.usable = pass > 0;
        if (s.usable) s.message += " (kept pass " + std::to_string(pass) + ")";
        break;
      }
      current = next;
      s.usable = true;
    }
    *out = s.usable ? current : init;
    return s.usable;
  } catch (const std::exception& ex) {
    s.usable = false;
    s.message = ex.what();
  } catch (...) {
    s.usable = false;
    s.message = "unknown exception";
  }
  if (out != nullptr) *out = init;
  return false;
}

}  // namespace deck
