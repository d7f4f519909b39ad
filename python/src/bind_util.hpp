// Helpers shared by the binding sources: plain-struct binding (fields, keyword constructor,
// repr, to_dict, equality), image conversion from numpy, and the per-module entry points.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "deck/core/image_view.hpp"

namespace deck::py_bind {

namespace py = pybind11;

// Entry points, one per binding source.
void BindCore(py::module_& m);
void BindDetector(py::module_& m);
void BindIo(py::module_& m);
void BindEval(py::module_& m);
void BindResults(py::module_& m);
void BindRefine(py::module_& m);
void BindTrack(py::module_& m);
void BindServo(py::module_& m);
void BindMission(py::module_& m);
void BindEstimate(py::module_& m);
void BindGuidance(py::module_& m);
void BindSynth(py::module_& m);
void BindSim(py::module_& m);

// Adds __init__(*args, **kwargs), __repr__, to_dict, __eq__, copy support and a __setattr__
// that names the field and its expected type on a TypeError, to a struct class whose public
// fields are `names` (in declaration order) of the Python types `types`.
void AddStructProtocol(py::handle cls, const std::vector<std::string>& names,
                       const std::vector<std::string>& types);

/// The Python type a C++ field takes, as a user reads it ("float", "int", "bool", "str",
/// "list of float", "float or None", a bound class's or enum's name).
template <class M>
struct PyTypeName {
  static std::string get() {
    if constexpr (std::is_same_v<M, bool>) {
      return "bool";
    } else if constexpr (std::is_enum_v<M>) {
      return Registered() + " (or its name as a str)";
    } else if constexpr (std::is_integral_v<M>) {
      return "int";
    } else if constexpr (std::is_floating_point_v<M>) {
      return "float";
    } else if constexpr (std::is_same_v<M, std::string>) {
      return "str";
    } else {
      return Registered() + " (or a dict of its fields)";
    }
  }
  static std::string Registered() {
    const py::detail::type_info* t = py::detail::get_type_info(typeid(M));
    if (t == nullptr) return "object";
    const std::string full = t->type->tp_name;  // "deck._deck.servo.VelocityLimits"
    return full.substr(full.rfind('.') + 1);
  }
};
template <class X>
struct PyTypeName<std::optional<X>> {
  static std::string get() { return PyTypeName<X>::get() + " or None"; }
};
template <class X, class A>
struct PyTypeName<std::vector<X, A>> {
  static std::string get() { return "list of " + PyTypeName<X>::get(); }
};
template <class X, size_t N>
struct PyTypeName<std::array<X, N>> {
  static std::string get() { return "list of " + std::to_string(N) + " " + PyTypeName<X>::get(); }
};
// Sets the fields of struct object `o` from constructor arguments (TypeError on unknown ones).
void ApplyFieldArgs(py::object& o, const py::args& args, const py::kwargs& kwargs);

/// Binds a plain C++ struct as a Python class with read-write fields, a constructor taking
/// the fields by position or keyword (defaults for the rest), a readable repr and to_dict().
template <class T>
class StructBinder {
 public:
  StructBinder(py::handle scope, const char* name, const char* doc) : cls_(scope, name, doc) {}

  template <class M>
  StructBinder& field(const char* name, M T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    names_.emplace_back(name);
    types_.push_back(PyTypeName<M>::get());
    return *this;
  }

  /// Finishes the class; returns it for extra methods.
  py::class_<T> done() {
    cls_.def(py::init([](const py::args& args, const py::kwargs& kwargs) {
               py::object o = py::cast(T());
               ApplyFieldArgs(o, args, kwargs);
               return o.cast<T>();
             }),
             "Fields by position (declaration order) or keyword; the others keep their "
             "documented defaults.");
    cls_.def("__copy__", [](const T& self) { return T(self); });
    cls_.def(
        "__deepcopy__", [](const T& self, const py::handle&) { return T(self); }, py::arg("memo"));
    AddStructProtocol(cls_, names_, types_);
    return cls_;
  }

  py::class_<T>& cls() { return cls_; }

 private:
  py::class_<T> cls_;
  std::vector<std::string> names_, types_;
};

/// Raises ValueError(why) when `params.IsValid(&why)` fails; `what` names the params class.
template <class P>
void RequireValid(const P& params, const char* what) {
  std::string why;
  if (!params.IsValid(&why)) throw py::value_error(std::string("invalid ") + what + ": " + why);
}

/// Binds `is_valid()` (bool) and `why_invalid()` (str, empty when valid) on a params class.
template <class P>
void AddValidity(py::class_<P>& cls) {
  cls.def(
      "is_valid", [](const P& p) { return p.IsValid(nullptr); },
      "True when every field is in range.");
  cls.def(
      "why_invalid",
      [](const P& p) {
        std::string why;
        return p.IsValid(&why) ? std::string() : why;
      },
      "Empty when valid, else the field and the rule it breaks.");
}

/// An 8-bit grayscale image taken from a numpy array: a view of the caller's pixels when the
/// array is 2-D uint8 with unit column stride (any positive row stride), else a converted
/// copy held here (HxWx3 colour, see ToGray rule). Keeps the array alive.
class GrayInput {
 public:
  /// Throws TypeError (not a numpy array, wrong dtype) or ValueError (shape, strides) with
  /// `arg` naming the argument.
  GrayInput(const py::handle& obj, const char* arg);
  const ImageView& view() const { return view_; }
  bool copied() const { return !owned_.empty(); }

 private:
  py::array array_;
  std::vector<std::uint8_t> owned_;
  ImageView view_;
};

/// Luma of a BGR (or RGB) uint8 image with arbitrary strides, OpenCV's BGR2GRAY fixed-point
/// weights: Y = (4899 R + 9617 G + 1868 B + 8192) >> 14.
void LumaToGray(const std::uint8_t* data, int width, int height, std::ptrdiff_t row_stride,
                std::ptrdiff_t col_stride, std::ptrdiff_t ch_stride, bool rgb, std::uint8_t* out);

/// A numpy array owning a single-channel cv::Mat's pixels (no copy; the Mat lives in a
/// capsule). CV_8UC1 gives uint8, CV_32FC1 float32.
py::array MatToNumpy(cv::Mat&& mat);

/// A new (height, width) uint8 numpy array holding a copy of `view`.
py::array_t<std::uint8_t> ToNumpy(const ImageView& view);

}  // namespace deck::py_bind
