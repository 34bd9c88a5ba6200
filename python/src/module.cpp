// The Python extension module gelmech._gelmech (imported as `gelmech`, python/gelmech/__init__.py): the theory, the
// analyses on NumPy arrays, a small DEM system whose state is NumPy views onto its C++ arrays, and the consolidation
// experiment (scene, run, resume, results). One translation unit: the bindings are grouped by module in the
// bind_*.hpp headers; the six consolidation instantiations are not compiled here but linked from the program's
// runners (examples/protocol/run_*.cpp), which both use. Reference: docs/python.md.
#include "bind_theory.hpp"
#include "bind_dem.hpp"
#include "bind_analysis.hpp"
#include "bind_protocol.hpp"

#include "gelmech/core/version.hpp"

PYBIND11_MODULE(_gelmech, m) {
  namespace py = pybind11;
  m.doc() = "gelmech: contact mechanics and micromechanics of strongly attractive colloidal gels (docs/python.md)";
  m.attr("__version__") = gelmech::version_string;
  // gelmech's errors keep their messages ("where: name = value must ..."); InvalidArgument is a ValueError and
  // ComputationError a RuntimeError, so code that catches the built-in types catches these too.
  py::register_exception<gelmech::invalid_argument>(m, "InvalidArgument", PyExc_ValueError);
  py::register_exception<gelmech::runtime_error>(m, "ComputationError", PyExc_RuntimeError);
  gelmech_py::bind_theory(m);
  gelmech_py::bind_analysis(m);
  gelmech_py::bind_dem(m);
  gelmech_py::bind_protocol(m);
}
