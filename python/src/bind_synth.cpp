// Bindings of deck/synth (submodule deck.synth): deck rendering and annotated frame synthesis.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "bind_util.hpp"
#include "deck/synth/deck_pattern_render.hpp"
#include "deck/synth/synthesizer.hpp"

namespace deck::py_bind {

namespace {

using namespace deck::synth;

struct PySynthFrame {
  py::array image, deck_coverage, occlusion_mask;
  FrameTruth truth;
};

struct PySynthesizer {
  explicit PySynthesizer(const SynthParams& p) : synth(p) {}
  Synthesizer synth;
  SynthFrame frame;
  std::mutex mu;
};

py::array CopyOrNone(const cv::Mat& m) {
  if (m.empty()) return py::array();
  return MatToNumpy(m.clone());
}

}  // namespace

void BindSynth(py::module_& m) {
  using S = DeckPatternSpec;
  auto spec =
      StructBinder<S>(m, "DeckPatternSpec", "Proportions of the deck pattern, deck-plane metres.")
          .field("square_side_m", &S::square_side_m, "side of the white square, m")
          .field("ring_outer_radius_m", &S::ring_outer_radius_m, "outer radius of the ring, m")
          .field("ring_inner_ratio", &S::ring_inner_ratio, "inner / outer radius, (0, 1)")
          .field("cross_arm_width_m", &S::cross_arm_width_m, "full width of a cross arm, m")
          .field("cross_half_length_m", &S::cross_half_length_m, "centre to arm end, m")
          .field("cross_angle_rad", &S::cross_angle_rad, "arm direction from deck x, rad")
          .field("border_width_m", &S::border_width_m, "dark band around the square, m")
          .field("center_square_side_m", &S::center_square_side_m,
                 "central marker placeholder side, m (0: none)")
          .done();
  AddValidity(spec);
  spec.def_static("standard", &S::Standard, "The standard MBZIRC deck.")
      .def_static("thin", &S::Thin, "The thin gascola variant.")
      .def("outer_half_side", &S::OuterHalfSide)
      .def("ring_inner_radius", &S::RingInnerRadius);

  auto shading =
      StructBinder<DeckShading>(m, "DeckShading", "Intensities and quality of a render.")
          .field("white_level", &DeckShading::white_level, "0..255")
          .field("black_level", &DeckShading::black_level, "0..255")
          .field("border_level", &DeckShading::border_level, "0..255")
          .field("marker_level", &DeckShading::marker_level, "0..255")
          .field("supersample", &DeckShading::supersample, "samples per pixel per axis, 1..16")
          .done();
  AddValidity(shading);

  py::enum_<DeckPaint>(m, "DeckPaint")
      .value("NONE", DeckPaint::kNone)
      .value("WHITE", DeckPaint::kWhite)
      .value("BLACK", DeckPaint::kBlack)
      .value("BORDER", DeckPaint::kBorder)
      .value("MARKER", DeckPaint::kMarker);
  m.def("paint_at", &PaintAt, py::arg("spec"), py::arg("x_m"), py::arg("y_m"));

  m.def(
      "render_deck",
      [](const S& s, const Homography& H, const DeckShading& sh, py::array image) {
        const py::dtype dt = image.dtype();
        int type;
        if (dt.kind() == 'u' && dt.itemsize() == 1) {
          type = CV_8UC1;
        } else if (dt.kind() == 'f' && dt.itemsize() == 4) {
          type = CV_32FC1;
        } else {
          throw py::type_error("render_deck: image must be uint8 or float32, got " +
                               py::str(dt).cast<std::string>());
        }
        if (image.ndim() != 2) throw py::value_error("render_deck: image must be 2-D (H, W)");
        if (!image.writeable()) throw py::value_error("render_deck: image is read-only");
        if (image.strides(1) != image.itemsize() ||
            image.strides(0) < image.shape(1) * image.itemsize()) {
          throw py::value_error(
              "render_deck: rows must be contiguous; use numpy.ascontiguousarray");
        }
        cv::Mat mat(static_cast<int>(image.shape(0)), static_cast<int>(image.shape(1)), type,
                    image.mutable_data(), static_cast<size_t>(image.strides(0)));
        cv::Mat coverage;
        bool ok;
        {
          py::gil_scoped_release release;
          ok = RenderDeck(s, H, sh, &mat, &coverage);
        }
        if (!ok) throw py::value_error("render_deck: invalid spec, shading or singular H");
        return MatToNumpy(std::move(coverage));
      },
      py::arg("spec"), py::arg("H_img_deck"), py::arg("shading"), py::arg("image"),
      "Renders the deck in place into `image` (2-D uint8 or float32) through the row-major "
      "homography H (deck metres -> px); returns the coverage (uint8 0..255).");
  m.def(
      "render_deck_pattern",
      [](const S& s, int size_px, const DeckShading& sh, double background) {
        cv::Mat out = RenderDeckPattern(s, size_px, sh, background);
        if (out.empty()) throw py::value_error("render_deck_pattern: invalid input");
        return MatToNumpy(std::move(out));
      },
      py::arg_v("spec", S(), "DeckPatternSpec()"), py::arg("size_px") = 512,
      py::arg_v("shading", DeckShading(), "DeckShading()"), py::arg("background") = 0.0,
      "The flat deck as a size_px x size_px uint8 image.");
  m.def(
      "project_point",
      [](const Homography& H, double x, double y) -> std::optional<py::tuple> {
        double u, v;
        if (!ProjectPoint(H, x, y, &u, &v)) return std::nullopt;
        return py::make_tuple(u, v);
      },
      py::arg("H"), py::arg("x_m"), py::arg("y_m"), "(u, v) px, or None behind the camera.");
  m.def(
      "project_circle",
      [](const Homography& H, double r) -> std::optional<Ellipse> {
        Ellipse e;
        if (!ProjectCircle(H, r, &e)) return std::nullopt;
        return e;
      },
      py::arg("H"), py::arg("radius_m"), "Exact image of the deck-plane circle, or None.");
  m.def("homography_from_pose", &HomographyFromPose, py::arg("fx"), py::arg("fy"), py::arg("cx"),
        py::arg("cy"), py::arg("r1"), py::arg("r2"), py::arg("t"),
        "H = K [r1 r2 t] (row-major 9 values).");

  using C = CloseRangeParams;
  auto cr = StructBinder<C>(m, "CloseRangeParams", "Camera path of a close-range descent.")
                .field("start_distance_m", &C::start_distance_m, "")
                .field("end_distance_m", &C::end_distance_m, "")
                .field("start_offset_m", &C::start_offset_m, "")
                .field("max_tilt_deg", &C::max_tilt_deg, "")
                .field("deck_height_m", &C::deck_height_m, "")
                .done();
  AddValidity(cr);

  using P = SynthParams;
  auto sp = StructBinder<P>(m, "SynthParams", "Everything the synthesizer draws (seeded).")
                .field("seed", &P::seed, "all randomness derives from it")
                .field("frames", &P::frames, "")
                .field("width", &P::width, "px")
                .field("height", &P::height, "px")
                .field("hfov_deg", &P::hfov_deg, "")
                .field("negative_probability", &P::negative_probability, "")
                .field("border_cut_probability", &P::border_cut_probability, "")
                .field("partial_probability", &P::partial_probability, "")
                .field("thin_pattern_probability", &P::thin_pattern_probability, "")
                .field("min_ring_radius_px", &P::min_ring_radius_px, "")
                .field("max_ring_radius_px", &P::max_ring_radius_px, "")
                .field("max_tilt_deg", &P::max_tilt_deg, "")
                .field("noise_sigma_min", &P::noise_sigma_min, "")
                .field("noise_sigma_max", &P::noise_sigma_max, "")
                .field("blur_sigma_max", &P::blur_sigma_max, "")
                .field("motion_blur_probability", &P::motion_blur_probability, "")
                .field("motion_blur_max_px", &P::motion_blur_max_px, "")
                .field("brightness_min", &P::brightness_min, "")
                .field("brightness_max", &P::brightness_max, "")
                .field("contrast_min", &P::contrast_min, "")
                .field("contrast_max", &P::contrast_max, "")
                .field("glare_probability", &P::glare_probability, "")
                .field("shadow_probability", &P::shadow_probability, "")
                .field("jpeg_quality", &P::jpeg_quality, "")
                .field("close_range", &P::close_range, "render one descent sequence")
                .field("close_range_params", &P::close_range_params, "CloseRangeParams")
                .field("camera", &P::camera,
                       "CameraModel; K.width > 0: its intrinsics and frame size replace hfov_deg, "
                       "and with apply_distortion frames go through its lens")
                .field("apply_distortion", &P::apply_distortion,
                       "False: the same scenes through the pinhole of camera.K")
                .done();
  AddValidity(sp);

  using T = FrameTruth;
  auto ft = StructBinder<T>(m, "FrameTruth", "Exact truth of one synthesized frame.")
                .field("has_target", &T::has_target, "")
                .field("annotated", &T::annotated, "")
                .field("ring_outer", &T::ring_outer,
                       "Ellipse of the ring's outer edge, frame px (through a lens: the "
                       "least-squares ellipse of its distorted outline)")
                .field("ring_outer_undistorted", &T::ring_outer_undistorted,
                       "the exact ellipse in undistorted px")
                .field("annotation", &T::annotation, "AnnotatedEllipse (W <= H, degrees)")
                .field("center_valid", &T::center_valid, "")
                .field("center_x_px", &T::center_x_px, "image of the deck centre")
                .field("center_y_px", &T::center_y_px, "")
                .field("border_cut", &T::border_cut, "")
                .field("occluded", &T::occluded, "")
                .field("thin_pattern", &T::thin_pattern, "")
                .field("distance_m", &T::distance_m, "")
                .field("p_cam_deck_m", &T::p_cam_deck_m, "deck centre, camera frame, m")
                .field("n_cam_deck", &T::n_cam_deck, "deck normal towards the camera")
                .field("H_img_deck", &T::H_img_deck, "deck metres -> px, row-major 9")
                .done();
  (void)ft;

  py::class_<PySynthFrame>(m, "SynthFrame", "One rendered frame (arrays are copies).")
      .def_readonly("image", &PySynthFrame::image, "(H, W) uint8")
      .def_readonly("deck_coverage", &PySynthFrame::deck_coverage, "(H, W) uint8")
      .def_readonly("occlusion_mask", &PySynthFrame::occlusion_mask, "(H, W) uint8")
      .def_readonly("truth", &PySynthFrame::truth, "FrameTruth")
      .def("__repr__", [](const PySynthFrame& f) {
        return "SynthFrame(image=<" + std::to_string(f.image.shape(0)) + "x" +
               std::to_string(f.image.shape(1)) +
               " uint8>, truth=" + py::repr(py::cast(f.truth)).cast<std::string>() + ")";
      });

  py::class_<PySynthesizer>(m, "Synthesizer", "Renders annotated frames for SynthParams.")
      .def(py::init([](const P& p) {
             RequireValid(p, "SynthParams");
             return std::make_unique<PySynthesizer>(p);
           }),
           py::arg("params"))
      .def_property_readonly("params", [](PySynthesizer& s) { return s.synth.params(); })
      .def(
          "render",
          [](PySynthesizer& s, int index) {
            PySynthFrame out;
            bool ok;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(s.mu);
              ok = s.synth.Render(index, &s.frame);
            }
            if (!ok) {
              throw py::index_error("Synthesizer.render: index " + std::to_string(index) +
                                    " outside [0, frames)");
            }
            out.image = CopyOrNone(s.frame.image);
            out.deck_coverage = CopyOrNone(s.frame.deck_coverage);
            out.occlusion_mask = CopyOrNone(s.frame.occlusion_mask);
            out.truth = s.frame.truth;
            return out;
          },
          py::arg("index"), "Frame `index` (depends only on seed and index).")
      .def("__len__", [](PySynthesizer& s) { return s.synth.params().frames; });

  m.def(
      "write_synth_set",
      [](const P& p, const std::string& dir) {
        RequireValid(p, "SynthParams");
        int positives = 0, border_cut = 0;
        Status st;
        {
          py::gil_scoped_release release;
          st = WriteSynthSet(p, dir, &positives, &border_cut);
        }
        if (!st.ok()) throw py::value_error(st.message());
        return py::make_tuple(positives, border_cut);
      },
      py::arg("params"), py::arg("dir"),
      "Writes frameNNNN.jpg + ground_truth.txt into `dir`; returns (positives, border_cut).");
}

}  // namespace deck::py_bind
