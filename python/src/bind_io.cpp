// Bindings of deck/io: imread (deck::LoadGray), video frames, dataset readers.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "bind_util.hpp"
#include "deck/io/dataset.hpp"
#include "deck/io/image_io.hpp"
#include "deck/io/natural_sort.hpp"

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
};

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

  py::class_<PyVideoReader>(m, "VideoReader",
                            "Frames of a video file as grayscale (H, W) uint8 arrays; iterable.")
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
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", [](PyVideoReader& r) {
        cv::Mat gray;
        bool ok;
        {
          py::gil_scoped_release release;
          ok = r.reader.Next(&gray);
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

  auto seq = StructBinder<Sequence>(m, "Sequence", "A folder of frames.")
                 .field("name", &Sequence::name, "folder name")
                 .field("dir", &Sequence::dir, "folder path")
                 .field("annotated", &Sequence::annotated, "has a ground_truth.txt")
                 .field("frames", &Sequence::frames, "list of FrameEntry, natural order")
                 .done();
  seq.def("__len__", [](const Sequence& s) { return s.frames.size(); });

  auto problem = StructBinder<Problem>(m, "Problem", "A problem found while reading.")
                     .field("file", &Problem::file, "")
                     .field("line", &Problem::line, "1-based, 0 when not a line")
                     .field("message", &Problem::message, "")
                     .done();
  problem.def("__str__", &Problem::ToString);

  auto data = StructBinder<Dataset>(m, "Dataset", "Sequences and the problems met reading them.")
                  .field("sequences", &Dataset::sequences, "list of Sequence")
                  .field("problems", &Dataset::problems, "list of Problem")
                  .done();
  (void)data;

  m.def(
      "load_dataset",
      [](const py::handle& paths) {
        const std::vector<std::string> p = PathList(paths);
        Dataset out;
        Status s;
        {
          py::gil_scoped_release release;
          s = LoadDataset(p, &out);
        }
        if (!s.ok()) RaiseFileError(p.empty() ? std::string() : p.front(), s.message());
        return out;
      },
      py::arg("paths"),
      "Loads a path (or a list of paths), each one sequence folder or a folder of sequences. "
      "Raises FileNotFoundError / OSError naming the path; problems inside files are listed "
      "in Dataset.problems and the rest is loaded.");
  m.def(
      "load_sequence",
      [](const py::handle& dir) {
        const std::string d = PathArg(dir);
        Sequence out;
        std::vector<Problem> problems;
        Status s = LoadSequence(d, &out, &problems);
        if (!s.ok()) RaiseFileError(d, s.message());
        return py::make_tuple(out, problems);
      },
      py::arg("dir"), "(Sequence, problems) of one sequence folder.");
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

}  // namespace deck::py_bind
