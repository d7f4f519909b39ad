// deck._deck: the private compiled module re-exported by the pure-Python package `deck`.
// Also holds the shared helpers of bind_util.hpp (struct protocol, numpy image input).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "bind_util.hpp"

namespace deck::py_bind {

namespace {

std::string ShapeString(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i) s += ", ";
    s += std::to_string(a.shape(i));
  }
  if (a.ndim() == 1) s += ",";
  return s + ")";
}

std::string StridesString(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i) s += ", ";
    s += std::to_string(a.strides(i));
  }
  return s + ")";
}

bool IsEnum(const py::handle& v) {
  return py::hasattr(py::type::of(v), "__members__") && py::hasattr(v, "name");
}

// Plain Python values: nested structs as dicts, enums as their names (json.dumps works).
py::object ToPlain(const py::handle& v) {
  if (py::hasattr(v, "to_dict") && py::hasattr(v, "_fields")) return v.attr("to_dict")();
  if (IsEnum(v)) return v.attr("name");
  // Eigen members come as numpy arrays: plain (nested) lists compare and serialise.
  if (py::isinstance<py::array>(v)) return v.attr("tolist")();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    py::list out;
    for (py::handle x : v) out.append(ToPlain(x));
    return std::move(out);
  }
  return py::reinterpret_borrow<py::object>(v);
}

std::string FieldRepr(const py::handle& v) {
  if (py::isinstance<py::float_>(v)) return py::str("{:.6g}").attr("format")(v).cast<std::string>();
  if (py::isinstance<py::list>(v)) {
    std::string s = "[";
    bool first = true;
    for (py::handle x : v) {
      if (!first) s += ", ";
      first = false;
      s += FieldRepr(x);
    }
    return s + "]";
  }
  return py::repr(v).cast<std::string>();
}

}  // namespace

void AddStructProtocol(py::handle cls, const std::vector<std::string>& names,
                       const std::vector<std::string>& types) {
  py::tuple fields(names.size());
  for (size_t i = 0; i < names.size(); ++i) fields[i] = py::str(names[i]);
  py::setattr(cls, "_fields", fields);
  py::dict field_types;
  for (size_t i = 0; i < names.size() && i < types.size(); ++i)
    field_types[py::str(names[i])] = py::str(types[i]);
  py::setattr(cls, "_field_types", field_types);

  // Setting a field: an enum may be given by its name (to_dict gives names); a wrong type
  // is a TypeError naming the field and the type it takes, not pybind11's "incompatible
  // function arguments".
  py::cpp_function setattr(
      [](py::handle self, py::str name, py::object value) {
        static py::object object_setattr =
            py::module_::import("builtins").attr("object").attr("__setattr__");
        py::dict types = py::type::of(self).attr("_field_types");
        const bool is_field = types.contains(name);
        if (is_field && py::isinstance<py::str>(value)) {
          py::object current = self.attr(name);
          if (IsEnum(current)) {
            py::dict members = py::type::of(current).attr("__members__");
            if (!members.contains(value)) {
              std::string known;
              for (auto kv : members)
                known += (known.empty() ? "" : ", ") + py::str(kv.first).cast<std::string>();
              throw py::value_error(py::type::of(self).attr("__name__").cast<std::string>() + "." +
                                    name.cast<std::string>() + ": '" + value.cast<std::string>() +
                                    "' is not one of " + known);
            }
            value = members[value];
          }
        }
        try {
          object_setattr(self, name, value);
        } catch (py::error_already_set& e) {
          if (!is_field || !e.matches(PyExc_TypeError)) throw;
          std::string shown = py::repr(value).cast<std::string>();
          if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
          throw py::type_error(py::type::of(self).attr("__name__").cast<std::string>() + "." +
                               name.cast<std::string>() + ": expected " +
                               types[name].cast<std::string>() + ", got " +
                               py::type::of(value).attr("__name__").cast<std::string>() + " (" +
                               shown + ")");
        }
      },
      py::is_method(cls), py::name("__setattr__"));
  py::setattr(cls, "__setattr__", setattr);

  py::cpp_function repr(
      [](py::handle self) {
        std::string s = py::type::of(self).attr("__name__").cast<std::string>() + "(";
        bool first = true;
        for (py::handle f : self.attr("_fields")) {
          if (!first) s += ", ";
          first = false;
          s += f.cast<std::string>() + "=" + FieldRepr(self.attr(f));
        }
        return s + ")";
      },
      py::is_method(cls), py::name("__repr__"));
  py::setattr(cls, "__repr__", repr);

  py::cpp_function to_dict(
      [](py::handle self) {
        py::dict d;
        for (py::handle f : self.attr("_fields")) d[f] = ToPlain(self.attr(f));
        return d;
      },
      py::is_method(cls), py::name("to_dict"),
      py::doc("The fields as a dict (nested structs as dicts); `Type(**d)` rebuilds it."));
  py::setattr(cls, "to_dict", to_dict);

  py::cpp_function eq(
      [](py::handle self, py::handle other) -> py::object {
        if (!py::type::of(self).is(py::type::of(other)))
          return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        return py::bool_(self.attr("to_dict")().equal(other.attr("to_dict")()));
      },
      py::is_method(cls), py::name("__eq__"), py::arg("other"));
  py::setattr(cls, "__eq__", eq);
  py::setattr(cls, "__hash__", py::none());

  // Pickling (worker processes, Ray tasks): rebuilt by the constructor from the field values
  // in declaration order (nested structs and enums pickle the same way).
  py::cpp_function reduce(
      [](py::handle self) {
        py::tuple fields = self.attr("_fields");
        py::tuple values(fields.size());
        for (size_t i = 0; i < fields.size(); ++i) values[i] = self.attr(fields[i]);
        return py::make_tuple(py::type::of(self), values);
      },
      py::is_method(cls), py::name("__reduce__"));
  py::setattr(cls, "__reduce__", reduce);
}

// Applies positional and keyword field values to a freshly built struct object `o`.
void ApplyFieldArgs(py::object& o, const py::args& args, const py::kwargs& kwargs) {
  py::tuple fields = o.attr("_fields");
  const std::string type_name = py::type::of(o).attr("__name__").cast<std::string>();
  if (args.size() > fields.size()) {
    throw py::type_error(type_name + "() takes at most " + std::to_string(fields.size()) +
                         " positional arguments (" + std::to_string(args.size()) + " given)");
  }
  auto set = [&](const py::handle& name, const py::handle& value) {
    py::object current = o.attr(name);
    if (py::isinstance<py::dict>(value) && py::hasattr(current, "_fields")) {
      py::dict d = py::reinterpret_borrow<py::dict>(value);
      py::setattr(o, name, py::type::of(current)(**d));
    } else {
      py::setattr(o, name, value);
    }
  };
  for (size_t i = 0; i < args.size(); ++i) set(fields[i], args[i]);
  for (auto kv : kwargs) {
    bool known = false;
    for (py::handle f : fields) known = known || f.equal(kv.first);
    if (!known) {
      throw py::type_error(type_name + "() got an unexpected keyword argument '" +
                           py::str(kv.first).cast<std::string>() + "'");
    }
    set(kv.first, kv.second);
  }
}

void LumaToGray(const std::uint8_t* data, int width, int height, std::ptrdiff_t row_stride,
                std::ptrdiff_t col_stride, std::ptrdiff_t ch_stride, bool rgb, std::uint8_t* out) {
  const std::ptrdiff_t b_off = rgb ? 2 * ch_stride : 0;
  const std::ptrdiff_t r_off = rgb ? 0 : 2 * ch_stride;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = data + y * row_stride;
    std::uint8_t* o = out + static_cast<std::ptrdiff_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = row + x * col_stride;
      const unsigned v = 1868u * p[b_off] + 9617u * p[ch_stride] + 4899u * p[r_off] + 8192u;
      o[x] = static_cast<std::uint8_t>(v >> 14);
    }
  }
}

GrayInput::GrayInput(const py::handle& obj, const char* arg) {
  if (!py::isinstance<py::array>(obj)) {
    throw py::type_error(std::string(arg) + ": expected a numpy.ndarray of dtype uint8, got " +
                         py::type::of(obj).attr("__name__").cast<std::string>());
  }
  array_ = py::reinterpret_borrow<py::array>(obj);
  const py::dtype dt = array_.dtype();
  if (dt.kind() != 'u' || dt.itemsize() != 1) {
    throw py::type_error(std::string(arg) + ": expected dtype uint8, got " +
                         py::str(dt).cast<std::string>() +
                         " (scale to 0..255 and use .astype(numpy.uint8))");
  }
  const py::ssize_t nd = array_.ndim();
  const bool colour = nd == 3 && (array_.shape(2) == 3 || array_.shape(2) == 4);
  const bool gray = nd == 2 || (nd == 3 && array_.shape(2) == 1);
  if (!colour && !gray) {
    throw py::value_error(std::string(arg) +
                          ": expected a 2-D (H, W) grayscale or (H, W, 3) BGR image, got shape " +
                          ShapeString(array_));
  }
  const py::ssize_t h = array_.shape(0), w = array_.shape(1);
  if (h > std::numeric_limits<int>::max() / 2 || w > std::numeric_limits<int>::max() / 2) {
    throw py::value_error(std::string(arg) + ": image too large, shape " + ShapeString(array_));
  }
  const auto* data = static_cast<const std::uint8_t*>(array_.data());
  if (h == 0 || w == 0) {
    view_ = ImageView(nullptr, static_cast<int>(w), static_cast<int>(h), 0);
    return;
  }
  const py::ssize_t s0 = array_.strides(0), s1 = array_.strides(1);
  if (gray) {
    if (s1 != 1 || s0 < w) {
      throw py::value_error(std::string(arg) +
                            ": pixels of a row must be contiguous (column stride 1, row stride "
                            ">= width), got strides " +
                            StridesString(array_) + "; pass numpy.ascontiguousarray(image)");
    }
    view_ = ImageView(data, static_cast<int>(w), static_cast<int>(h), s0);
    return;
  }
  // Colour: BGR(A) order as OpenCV's imread returns it; any strides; converted (a copy).
  owned_.resize(static_cast<size_t>(h) * static_cast<size_t>(w));
  const py::ssize_t s2 = array_.strides(2);
  {
    py::gil_scoped_release release;
    LumaToGray(data, static_cast<int>(w), static_cast<int>(h), s0, s1, s2, false, owned_.data());
  }
  view_ = ImageView(owned_.data(), static_cast<int>(w), static_cast<int>(h), w);
}

py::array MatToNumpy(cv::Mat&& mat) {
  auto* owner = new cv::Mat(std::move(mat));
  py::capsule base(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
  const py::dtype dt =
      owner->depth() == CV_32F ? py::dtype::of<float>() : py::dtype::of<std::uint8_t>();
  return py::array(
      dt, {static_cast<py::ssize_t>(owner->rows), static_cast<py::ssize_t>(owner->cols)},
      {static_cast<py::ssize_t>(owner->step[0]), static_cast<py::ssize_t>(owner->elemSize())},
      owner->data, base);
}

py::array_t<std::uint8_t> ToNumpy(const ImageView& view) {
  py::array_t<std::uint8_t> out(
      {static_cast<py::ssize_t>(view.height), static_cast<py::ssize_t>(view.width)});
  auto* dst = out.mutable_data();
  for (int y = 0; y < view.height; ++y) {
    std::memcpy(dst + static_cast<std::ptrdiff_t>(y) * view.width, view.row(y),
                static_cast<size_t>(view.width));
  }
  return out;
}

}  // namespace deck::py_bind

PYBIND11_MODULE(_deck, m) {
  namespace py = pybind11;
  using namespace deck::py_bind;
  m.doc() =
      "Private compiled module of the `deck` package (import `deck` instead). C++17 library "
      "for finding, tracking and landing on the MBZIRC deck.";
  m.attr("__version__") = DECK_VERSION_STRING;

  m.def(
      "_image_view_info",
      [](const py::handle& image) {
        GrayInput in(image, "image");
        return py::make_tuple(reinterpret_cast<std::uintptr_t>(in.view().data), in.view().width,
                              in.view().height, in.view().stride_bytes, in.copied());
      },
      py::arg("image"),
      "Debug helper: (data address, width, height, row stride, copied) of the grayscale view "
      "the C++ side would see for `image`.");
  m.def(
      "to_gray",
      [](const py::handle& image, const std::string& order) {
        if (order != "bgr" && order != "rgb") {
          throw py::value_error("to_gray: order must be 'bgr' or 'rgb', got '" + order + "'");
        }
        if (py::isinstance<py::array>(image)) {
          py::array a = py::reinterpret_borrow<py::array>(image);
          if (a.ndim() == 3 && (a.shape(2) == 3 || a.shape(2) == 4) && a.dtype().kind() == 'u' &&
              a.dtype().itemsize() == 1) {
            const int h = static_cast<int>(a.shape(0)), w = static_cast<int>(a.shape(1));
            py::array_t<std::uint8_t> out({a.shape(0), a.shape(1)});
            const auto* src = static_cast<const std::uint8_t*>(a.data());
            auto* dst = out.mutable_data();
            const auto s0 = a.strides(0), s1 = a.strides(1), s2 = a.strides(2);
            {
              py::gil_scoped_release release;
              LumaToGray(src, w, h, s0, s1, s2, order == "rgb", dst);
            }
            return out;
          }
        }
        GrayInput in(image, "image");
        return ToNumpy(in.view());
      },
      py::arg("image"), py::arg("order") = "bgr",
      "8-bit grayscale copy of `image`: a (H, W) or (H, W, 1) uint8 array is copied as is; an "
      "(H, W, 3) or (H, W, 4) uint8 array is converted with OpenCV's BGR2GRAY luma weights "
      "(Y = 0.299 R + 0.587 G + 0.114 B, fixed point), its channels read in `order` "
      "('bgr' as cv2.imread gives, or 'rgb' as matplotlib / PIL give); alpha is ignored.");

  BindCore(m);
  BindCamera(m);
  BindDetector(m);
  BindIo(m);
  BindEval(m);
  BindResults(m);
  BindRefine(m);
  BindTrack(m);
  py::module_ servo = m.def_submodule("servo", "Image-based visual servoing and the gimbal law.");
  BindServo(servo);
  py::module_ mission =
      m.def_submodule("mission", "Passing-vehicle laser sensing and the landing state machine.");
  BindMission(mission);
  py::module_ estimate = m.def_submodule(
      "estimate", "The deck ring in a virtual level camera and the deck motion estimator.");
  BindEstimate(estimate);
  py::module_ guidance = m.def_submodule(
      "guidance", "Rendezvous and landing guidance, level-feature servo, landing mission.");
  BindGuidance(guidance);
  py::module_ synth =
      m.def_submodule("synth", "Seeded synthesis of annotated MBZIRC-like deck frames.");
  BindSynth(synth);
  py::module_ sim = m.def_submodule(
      "sim", "Seeded closed-loop truck-pass simulation: the real pipeline on rendered frames.");
  BindSim(sim);
  // Registered so that `from deck._deck.servo import X` works like a real submodule import.
  py::dict modules = py::module_::import("sys").attr("modules");
  for (const char* name : {"servo", "mission", "synth", "sim"}) {
    modules[py::str(m.attr("__name__").cast<std::string>() + "." + name)] = m.attr(name);
  }
}
