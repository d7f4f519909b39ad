// Bindings of deck/io: imread (deck::LoadGray), video frames, dataset readers.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <variant>
#include <vector>

#include "bind_util.hpp"
#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"
#include "deck/io/natural_sort.hpp"
#include "deck/io/results.hpp"

namespace deck::py_bind {

namespace {

[[noreturn]] void RaiseFileError(const std::string& path, const std::string& message) {
  std::error_code ec;
  PyObject* type = std::filesystem::exists(path, ec) ? PyExc_OSError : PyExc_FileNotFoundError;
  // OSError(errno, strerror, filename) keeps the file name in .filename.
  py::object err = py::reinterpret_borrow<py::object>(type)(type == PyExc_FileNotFoundError ? 2 : 5,
                                                            message, path);
  PyErr_SetObject(type, err.ptr());
  throw py::error_already_set();
}

std::string PathArg(const py::handle& p) {
  return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>();
}

std::vector<std::string> PathList(const py::handle& paths) {
  std::vector<std::string> out;
  if (py::isinstance<py::str>(paths) || py::isinstance<py::bytes>(paths) ||
      py::hasattr(paths, "__fspath__")) {
    out.push_back(PathArg(paths));
  } else {
    for (py::handle p : paths) out.push_back(PathArg(p));
  }
  return out;
}

struct PyVideoReader {
  VideoReader reader;
  std::string path;
  DecodeReport last;
};

// A results field list as a dict: names with a dot nest, no value is None.
py::dict FieldsToDict(const FieldList& fields) {
  py::dict out;
  for (const Field& f : fields) {
    py::dict at = out;
    std::string name = f.name;
    for (size_t dot; (dot = name.find('.')) != std::string::npos; name = name.substr(dot + 1)) {
      const py::str key(name.substr(0, dot));
      if (!at.contains(key)) at[key] = py::dict();
      at = at[key].cast<py::dict>();
    }
    py::object v = py::none();
    if (std::holds_alternative<bool>(f.value)) {
      v = py::bool_(std::get<bool>(f.value));
    } else if (std::holds_alternative<long long>(f.value)) {
      v = py::int_(std::get<long long>(f.value));
    } else if (std::holds_alternative<double>(f.value)) {
      const double d = std::get<double>(f.value);
      if (std::isfinite(d)) v = py::float_(d);
    } else if (std::holds_alternative<std::string>(f.value)) {
      v = py::str(std::get<std::string>(f.value));
    }
    at[py::str(name)] = v;
  }
  return out;
}

// (image or None, DecodeReport) of a decode.
py::tuple ImageAndReport(const Status& s, cv::Mat&& gray, const DecodeReport& r) {
  return py::make_tuple(s.ok() ? py::object(MatToNumpy(std::move(gray))) : py::object(py::none()),
                        r);
}

}  // namespace

void BindIo(py::module_& m) {
  m.def(
      "imread",
      [](const py::handle& path) {
        const std::string p = PathArg(path);
        cv::Mat gray;
        Status s;
        {
          py::gil_scoped_release release;
          s = LoadGray(p, &gray);
        }
        if (!s.ok()) RaiseFileError(p, s.message());
        return MatToNumpy(std::move(gray));
      },
      py::arg("path"),
      "Reads an image file as an 8-bit grayscale (H, W) numpy array with deck::LoadGray: "
      "grayscale is taken as is, 8-bit BGR/BGRA is converted with OpenCV's luma weights, other "
      "depths are rejected. Raises FileNotFoundError / OSError whose message names the file.");

  py::enum_<FrameError>(m, "FrameError",
                        "What reading a frame met; the `error` column of run/eval results.")
      .value("NONE", FrameError::kNone, "read cleanly")
      .value("UNREADABLE", FrameError::kUnreadable, "missing, empty or not decodable: no pixels")
      .value("UNSUPPORTED", FrameError::kUnsupported, "a pixel format the rule rejects")
      .value("TRUNCATED", FrameError::kTruncated, "data ends early; the rest filled with grey")
      .value("CORRUPT", FrameError::kCorrupt, "corrupt data the decoder recovered from");
  m.def(
      "frame_error_name", [](FrameError e) { return std::string(ToString(e)); }, py::arg("error"),
      "The name written in the `error` column: '', 'unreadable', 'unsupported', 'truncated', "
      "'corrupt'.");
  auto report =
      StructBinder<DecodeReport>(m, "DecodeReport", "How one frame was decoded.")
          .field("error", &DecodeReport::error, "FrameError")
          .field("warnings", &DecodeReport::warnings, "decoder warnings met on this frame")
          .field("message", &DecodeReport::message,
                 "the error, or the first warning, naming the file; empty if none")
          .done();
  (void)report;
  m.def(
      "load_gray",
      [](const py::handle& path) {
        const std::string p = PathArg(path);
        cv::Mat gray;
        DecodeReport r;
        Status s;
        {
          py::gil_scoped_release release;
          s = LoadGray(p, &gray, &r);
        }
        return ImageAndReport(s, std::move(gray), r);
      },
      py::arg("path"),
      "(image or None, DecodeReport): like imread, but never raises for a bad file; the report "
      "says what the decoder met (truncated, corrupt, ...), naming the file.");
  m.def(
      "decode_gray",
      [](const py::bytes& data, const std::string& name) {
        const std::string bytes = data;
        cv::Mat gray;
        DecodeReport r;
        Status s;
        {
          py::gil_scoped_release release;
          s = DecodeGray(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), name,
                         &gray, &r);
        }
        return ImageAndReport(s, std::move(gray), r);
      },
      py::arg("data"), py::arg("name") = "<bytes>",
      "(image or None, DecodeReport) of an encoded image in memory (e.g. a compressed image "
      "message); `name` names it in messages.");

  py::class_<PyVideoReader>(m, "VideoReader",
                            "Frames of a video file as grayscale (H, W) uint8 arrays; iterable. "
                            "Read with FFmpeg; damaged packets are skipped and listed in "
                            "`warnings`; a frame whose size differs from the declared one stops "
                            "the stream (OSError).")
      .def(py::init([](const py::handle& path) {
             auto r = std::make_unique<PyVideoReader>();
             r->path = PathArg(path);
             Status s = r->reader.Open(r->path);
             if (!s.ok()) RaiseFileError(r->path, s.message());
             return r;
           }),
           py::arg("path"))
      .def_property_readonly("fps", [](PyVideoReader& r) { return r.reader.fps(); })
      .def_property_readonly("announced_frames",
                             [](PyVideoReader& r) { return r.reader.announced_frames(); })
      .def_property_readonly("frame_index", [](PyVideoReader& r) { return r.reader.frame_index(); })
      .def_property_readonly(
          "frame_time_s", [](PyVideoReader& r) { return r.reader.frame_time_s(); },
          "presentation time of the last frame, s (nan when the stream gives none)")
      .def_property_readonly("width", [](PyVideoReader& r) { return r.reader.width(); })
      .def_property_readonly("height", [](PyVideoReader& r) { return r.reader.height(); })
      .def_property_readonly(
          "warnings", [](PyVideoReader& r) { return r.reader.warnings(); },
          "decoder problems met so far (skipped packets, FFmpeg warnings), naming the file")
      .def_property_readonly(
          "last_report", [](PyVideoReader& r) { return r.last; },
          "DecodeReport of the last frame returned")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", [](PyVideoReader& r) {
        cv::Mat gray;
        bool ok;
        {
          py::gil_scoped_release release;
          ok = r.reader.Next(&gray, &r.last);
        }
        if (!ok) {
          if (!r.reader.error().empty()) RaiseFileError(r.path, r.reader.error());
          throw py::stop_iteration();
        }
        return MatToNumpy(std::move(gray));
      });
  m.def("looks_like_video", &LooksLikeVideo, py::arg("path"),
        "True when the extension names a video file.");

  py::enum_<Truth>(m, "Truth", "What the annotations say about a frame.")
      .value("NONE", Truth::kNone, "the sequence has no annotations")
      .value("POSITIVE", Truth::kPositive, "HasTarget=1 with an ellipse")
      .value("NEGATIVE", Truth::kNegative, "HasTarget=0")
      .value("UNANNOTATED", Truth::kUnannotated,
             "HasTarget=1 but never annotated: excluded from metrics");

  auto frame = StructBinder<FrameEntry>(m, "FrameEntry", "One frame of a sequence.")
                   .field("path", &FrameEntry::path, "full path of the image file")
                   .field("name", &FrameEntry::name, "file name inside the sequence folder")
                   .field("truth", &FrameEntry::truth, "Truth")
                   .field("ellipse", &FrameEntry::ellipse,
                          "truth (AnnotatedEllipse), meaningful for Truth.POSITIVE")
                   .field("line", &FrameEntry::line, "1-based line in ground_truth.txt, or 0")
                   .done();
  (void)frame;

  auto problem = StructBinder<Problem>(m, "Problem", "A problem found while reading.")
                     .field("file", &Problem::file, "")
                     .field("line", &Problem::line, "1-based, 0 when not a line")
                     .field("message", &Problem::message, "")
                     .done();
  problem.def("__str__", &Problem::ToString);

  auto seq = StructBinder<Sequence>(m, "Sequence", "A folder of frames.")
                 .field("name", &Sequence::name, "folder name")
                 .field("dir", &Sequence::dir, "folder path")
                 .field("annotated", &Sequence::annotated, "has a ground_truth.txt")
                 .field("frames", &Sequence::frames, "list of FrameEntry, natural order")
                 .field("problems", &Sequence::problems,
                        "list of Problem met reading this folder and its annotations")
                 .done();
  seq.def("__len__", [](const Sequence& s) { return s.frames.size(); });

  auto data = StructBinder<Dataset>(m, "Dataset", "Sequences and the problems met reading them.")
                  .field("sequences", &Dataset::sequences, "list of Sequence")
                  .field("problems", &Dataset::problems, "list of Problem")
                  .done();
  (void)data;

  m.def(
      "load_dataset",
      [](const py::handle& paths, bool annotations) {
        const std::vector<std::string> p = PathList(paths);
        Dataset out;
        Status s;
        LoadOptions o;
        o.annotations = annotations;
        {
          py::gil_scoped_release release;
          s = LoadDataset(p, &out, o);
        }
        if (!s.ok()) RaiseFileError(p.empty() ? std::string() : p.front(), s.message());
        return out;
      },
      py::arg("paths"), py::arg("annotations") = true,
      "Loads a path (or a list of paths), each one sequence folder or a folder of sequences. "
      "Raises FileNotFoundError / OSError naming the path; problems inside files are listed "
      "in Dataset.problems (and each Sequence.problems) and the rest is loaded. "
      "annotations=False: every image is a frame and ground_truth.txt is not read (what "
      "`run` does).");
  m.def(
      "load_sequence",
      [](const py::handle& dir, bool annotations) {
        const std::string d = PathArg(dir);
        Sequence out;
        LoadOptions o;
        o.annotations = annotations;
        Status s;
        {
          py::gil_scoped_release release;
          s = LoadSequence(d, &out, nullptr, o);
        }
        if (!s.ok()) RaiseFileError(d, s.message());
        return out;
      },
      py::arg("dir"), py::arg("annotations") = true,
      "One sequence folder as a Sequence; the problems met are in Sequence.problems (as "
      "load_dataset gives Dataset.problems). Raises FileNotFoundError / OSError naming it.");
  m.def(
      "parse_annotations",
      [](const std::string& text, const std::string& file) {
        std::vector<Problem> problems;
        auto rows = ParseAnnotations(text, file, &problems);
        return py::make_tuple(rows, problems);
      },
      py::arg("text"), py::arg("file") = "<string>",
      "(rows, problems) parsed from ground_truth.txt text; `file` names it in problems.");
  m.def(
      "read_annotations",
      [](const py::handle& path) {
        const std::string p = PathArg(path);
        std::vector<FrameEntry> rows;
        std::vector<Problem> problems;
        Status s = ReadAnnotations(p, &rows, &problems);
        if (!s.ok()) RaiseFileError(p, s.message());
        return py::make_tuple(rows, problems);
      },
      py::arg("path"), "(rows, problems) of an annotation file.");
  m.def("is_image_file", &IsImageFile, py::arg("path"), "True for the image extensions read.");
  m.def("dataset_dir_from_env", &DatasetDirFromEnv, py::arg("fallback"),
        "$DECK_DATASET_DIR when set, else `fallback`.");
  m.def(
      "natural_sort",
      [](std::vector<std::string> names) {
        NaturalSort(&names);
        return names;
      },
      py::arg("names"), "Names sorted with digit runs compared by value (frame2 < frame10).");
  m.attr("ANNOTATION_FILE") = kAnnotationFile;
}

// The results files: the one definition of the run/eval columns and JSON keys (after BindEval:
// EvalRecord holds an OutcomeKind, json_fields takes Metrics).
void BindResults(py::module_& m) {
  auto run = StructBinder<RunRecord>(m, "RunRecord",
                                     "One frame of `deckbench run` / `deck run` (README: Results "
                                     "files); write it with csv_row / json_fields.")
                 .field("file", &RunRecord::file, "image path, or '<video>#<index>'")
                 .field("found", &RunRecord::found, "")
                 .field("ellipse", &RunRecord::ellipse, "AnnotatedEllipse, when found")
                 .field("confidence", &RunRecord::confidence, "when found, [0, 1]")
                 .field("ms", &RunRecord::ms, "time of the detection or tracking call, ms")
                 .field("error", &RunRecord::error, "FrameError")
                 .field("sequence", &RunRecord::sequence, "the input's unique name")
                 .field("frame", &RunRecord::frame, "0-based index in the sequence or video")
                 .field("t_s", &RunRecord::t_s, "frame time, s (nan: none)")
                 .field("track_status", &RunRecord::track_status,
                        "with tracking: 'detected', 'predicted' or 'lost'")
                 .field("error_message", &RunRecord::error_message, "naming the file")
                 .done();
  (void)run;
  auto eval =
      StructBinder<EvalRecord>(m, "EvalRecord", "One frame of `deckbench eval` / `deck eval`.")
          .field("sequence", &EvalRecord::sequence, "")
          .field("file", &EvalRecord::file, "")
          .field("truth", &EvalRecord::truth, "Truth")
          .field("border_cut", &EvalRecord::border_cut, "")
          .field("found", &EvalRecord::found, "")
          .field("ellipse", &EvalRecord::ellipse, "AnnotatedEllipse, when found")
          .field("confidence", &EvalRecord::confidence, "")
          .field("outcome", &EvalRecord::outcome, "OutcomeKind")
          .field("scored_match", &EvalRecord::scored_match,
                 "found on a positive frame: the two errors are set")
          .field("center_error_px", &EvalRecord::center_error_px, "")
          .field("axis_error_pct", &EvalRecord::axis_error_pct, "")
          .field("ms", &EvalRecord::ms, "")
          .field("track_status", &EvalRecord::track_status, "")
          .field("reason", &EvalRecord::reason, "why a wrong frame is wrong (explain_outcome)")
          .field("error", &EvalRecord::error, "FrameError")
          .field("error_message", &EvalRecord::error_message, "")
          .done();
  (void)eval;
  auto summary =
      StructBinder<RunSummary>(m, "RunSummary", "Counts over the frames of a run.")
          .field("inputs", &RunSummary::inputs, "paths given")
          .field("inputs_unusable", &RunSummary::inputs_unusable, "paths that gave no frame at all")
          .field("frames", &RunSummary::frames, "records")
          .field("found", &RunSummary::found, "")
          .field("unreadable", &RunSummary::unreadable, "")
          .field("unsupported", &RunSummary::unsupported, "")
          .field("truncated", &RunSummary::truncated, "")
          .field("corrupt", &RunSummary::corrupt, "")
          .field("decoder_warnings", &RunSummary::decoder_warnings, "")
          .field("ms", &RunSummary::ms, "per frame with pixels")
          .done();
  summary.def("add", &RunSummary::Add, py::arg("record"), py::arg("warnings") = 0,
              "Counts one record (and its decoder warnings).");
  summary.def("usable", &RunSummary::usable, "frames that had pixels");
  m.attr("RUN_COLUMNS") = RunColumns();
  m.attr("EVAL_COLUMNS") = EvalColumns();
  m.def("csv_header", &CsvHeader, py::arg("columns"),
        "One CSV line (with newline) of column names, e.g. csv_header(RUN_COLUMNS).");
  m.def(
      "csv_row", [](const RunRecord& r) { return CsvRow(RunFields(r)); }, py::arg("record"),
      "One CSV line (with newline) of a RunRecord, in RUN_COLUMNS order.");
  m.def(
      "csv_row", [](const EvalRecord& r) { return CsvRow(EvalFields(r)); }, py::arg("record"),
      "One CSV line (with newline) of an EvalRecord, in EVAL_COLUMNS order.");
  m.def(
      "json_fields", [](const RunRecord& r) { return FieldsToDict(RunFields(r)); },
      py::arg("record"), "A RunRecord as its JSON object (the `frames` entries of run JSON).");
  m.def(
      "json_fields", [](const EvalRecord& r) { return FieldsToDict(EvalFields(r)); },
      py::arg("record"), "An EvalRecord as its JSON object.");
  m.def(
      "json_fields", [](const RunSummary& s) { return FieldsToDict(RunSummaryFields(s)); },
      py::arg("record"), "A RunSummary as the `summary` object of run JSON.");
  m.def(
      "json_fields", [](const Metrics& x) { return FieldsToDict(MetricsFields(x)); },
      py::arg("record"), "Metrics as the `overall` / `sequences` objects of eval JSON.");
}

}  // namespace deck::py_bind
