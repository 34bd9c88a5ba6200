// Helpers shared by the bindings: NumPy broadcasting for functions that return several arrays, conversions between
// NumPy arrays and the std::vector inputs of gelmech's functions, and Python values <-> nlohmann::json (the scene's
// own reader does all the validation). Errors are gelmech::invalid_argument with gelmech's message format
// ("where: name = value must ..."), which the module raises as gelmech.InvalidArgument (a ValueError).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gelmech/core/error.hpp"

namespace gelmech_py {

namespace py = pybind11;
using gelmech::throw_invalid_argument;
using darray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The shape of an array as text, "(5, 2)".
inline std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// A 1-d array of doubles as a vector (a scalar counts as one element).
inline std::vector<double> to_vector(const char* where, const char* name, const py::handle& obj) {
  darray a = darray::ensure(obj);
  if (!a) throw_invalid_argument(where, name, std::string(py::str(py::repr(obj))).c_str(), "must be an array of numbers");
  if (a.ndim() > 1)
    throw_invalid_argument(where, (std::string(name) + ".shape").c_str(), shape_text(a).c_str(), "must be (n,)");
  return std::vector<double>(a.data(), a.data() + a.size());
}

/// positions (n, 3) as xyz-interleaved doubles, the layout of dem::particles::x.
inline std::vector<double> to_xyz(const char* where, const char* name, const py::handle& obj) {
  darray a = darray::ensure(obj);
  if (!a) throw_invalid_argument(where, name, std::string(py::str(py::repr(obj))).c_str(), "must be an array of numbers");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw_invalid_argument(where, (std::string(name) + ".shape").c_str(), shape_text(a).c_str(), "must be (n, 3)");
  return std::vector<double>(a.data(), a.data() + a.size());
}

inline std::vector<bool> to_mask(const char* where, const char* name, const py::handle& obj) {
  if (obj.is_none()) return {};
  py::array_t<bool, py::array::c_style | py::array::forcecast> a =
      py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 1)
    throw_invalid_argument(where, name, std::string(py::str(py::repr(obj))).c_str(), "must be a 1-d array of booleans");
  return std::vector<bool>(a.data(), a.data() + a.size());
}

template <class T>
py::array_t<T> to_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

inline py::array_t<bool> to_array(const std::vector<bool>& v) {
  py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i];
  return a;
}

/// xyz-interleaved doubles as an (n, 3) array (a copy).
inline py::array_t<double> to_array_n3(const std::vector<double>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size() / 3), py::ssize_t(3)});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// Broadcasts the inputs against each other (NumPy's rules) into contiguous double arrays of one shape, for
/// functions whose result is a struct: each field becomes an output array of that shape (see outputs below).
struct broadcast {
  std::vector<darray> in;
  std::vector<py::ssize_t> shape;
  py::ssize_t size = 1;

  broadcast(const char* where, std::initializer_list<std::pair<const char*, py::object>> args) {
    py::list arrays;
    for (const auto& [name, obj] : args) {
      darray a = darray::ensure(obj);
      if (!a)
        throw_invalid_argument(where, name, std::string(py::str(py::repr(obj))).c_str(), "must be a number or an array of numbers");
      arrays.append(a);
    }
    py::module_ np = py::module_::import("numpy");
    py::list b;
    try {
      b = np.attr("broadcast_arrays")(*arrays);
    } catch (py::error_already_set&) {
      std::string shapes;
      for (auto a : arrays) shapes += (shapes.empty() ? "" : ", ") + shape_text(a.cast<py::array>());
      throw_invalid_argument(where, "shapes", shapes.c_str(), "must broadcast against each other");
    }
    // a C-contiguous copy of each broadcast view (np.ascontiguousarray would turn a 0-d array into a 1-d one)
    for (auto a : b) in.push_back(darray::ensure(np.attr("array")(a, py::arg("dtype") = "float64", py::arg("order") = "C")));
    const py::array first = in.front();
    for (py::ssize_t d = 0; d < first.ndim(); ++d) shape.push_back(first.shape(d));
    size = first.size();
  }
  double at(std::size_t arg, py::ssize_t k) const { return in[arg].data()[k]; }
};

/// Output arrays of one broadcast shape, returned as a dict of arrays (or of Python scalars for 0-d inputs).
class outputs {
 public:
  explicit outputs(const std::vector<py::ssize_t>& shape) : shape_(shape) {}
  double* real(const char* name) {
    reals_.emplace_back(name, py::array_t<double>(shape_));
    return reals_.back().second.mutable_data();
  }
  bool* flag(const char* name) {
    flags_.emplace_back(name, py::array_t<bool>(shape_));
    return flags_.back().second.mutable_data();
  }
  py::dict dict() const {
    py::dict d;
    for (const auto& [n, a] : reals_) d[n] = shape_.empty() ? py::object(py::float_(a.data()[0])) : py::object(a);
    for (const auto& [n, a] : flags_) d[n] = shape_.empty() ? py::object(py::bool_(a.data()[0])) : py::object(a);
    return d;
  }

 private:
  std::vector<py::ssize_t> shape_;
  std::vector<std::pair<const char*, py::array_t<double>>> reals_;
  std::vector<std::pair<const char*, py::array_t<bool>>> flags_;
};

// ---- Python values <-> JSON (for the scene: its own reader validates keys, types and ranges) -------------------

inline nlohmann::json to_json(const py::handle& o) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  py::module_ np = py::module_::import("numpy");
  if (py::isinstance(o, np.attr("bool_"))) return o.cast<bool>();
  if (py::isinstance<py::int_>(o) || py::isinstance(o, np.attr("integer"))) {
    PyObject* index = PyNumber_Index(o.ptr());
    if (index == nullptr) throw py::error_already_set();
    const auto i = py::reinterpret_steal<py::int_>(index);
    if (i < py::int_(0)) return i.cast<std::int64_t>();  // OverflowError beyond 64 bits, like any int conversion
    return i.cast<std::uint64_t>();
  }
  if (py::isinstance<py::float_>(o) || py::isinstance(o, np.attr("floating"))) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    nlohmann::json j = nlohmann::json::object();
    for (auto kv : o.cast<py::dict>()) j[py::str(kv.first).cast<std::string>()] = to_json(kv.second);
    return j;
  }
  if (py::isinstance<py::array>(o)) return to_json(o.attr("tolist")());
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    nlohmann::json j = nlohmann::json::array();
    for (auto e : o) j.push_back(to_json(e));
    return j;
  }
  throw py::type_error("gelmech: cannot convert " + std::string(py::str(py::repr(o))) + " to a scene value");
}

inline py::object from_json(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(from_json(e));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = from_json(it.value());
      return std::move(d);
    }
    default: return py::none();
  }
}

}  // namespace gelmech_py
