// The Python module: vkmorph's public API (<vkmorph/vkmorph.hpp>) under the same names, frames as numpy arrays.
// The package vkmorph (src/python/vkmorph/__init__.py) re-exports this extension, vkmorph._vkmorph.
#include <Python.h>

#include "python/bindings.h"

namespace vkmorph::python {

namespace {

// vkmorph.Error, created once and kept for the life of the process (exception translators outlive the module).
PyObject* errorType = nullptr;

void raise(const Error& e) {
    py::object error = py::reinterpret_steal<py::object>(PyObject_CallFunction(errorType, "s", e.what()));
    if (!error) throw py::error_already_set();
    error.attr("kind") = py::cast(e.kind());
    error.attr("setting") = py::str(e.setting());
    error.attr("problem") = py::str(e.problem());
    error.attr("vkResult") = py::int_(e.vkResult());
    error.attr("exitCode") = py::int_(e.exitCode());
    PyErr_SetObject(errorType, error.ptr());
}

} // namespace

[[noreturn]] void argumentError(const std::string& argument, const std::string& problem) {
    throw Error(ErrorKind::Input, argument, problem);
}

} // namespace vkmorph::python

PYBIND11_MODULE(_vkmorph, m) {
    using namespace vkmorph::python;
    m.doc() = "vkmorph: a headless Vulkan renderer that morphs 3D models; frames as numpy arrays.";
    errorType = PyErr_NewExceptionWithDoc(
        "vkmorph.Error",
        "The one error type vkmorph raises. kind (ErrorKind) says whether the input, the usage or the device was "
        "at fault; setting names the settings field (or argument) a bad value was given for ('' when the error is "
        "not about one) and problem is the message without it; vkResult is the VkResult of a Device error; "
        "exitCode is the CLI's (2 for Input and Usage, 1 otherwise).",
        PyExc_RuntimeError, nullptr);
    if (!errorType) throw py::error_already_set();
    py::handle type(errorType);
    type.attr("kind") = py::none(); // what an Error raised from Python itself carries
    type.attr("setting") = py::str("");
    type.attr("problem") = py::str("");
    type.attr("vkResult") = py::int_(0);
    type.attr("exitCode") = py::int_(1);
    m.add_object("Error", type); // the module holds a reference, errorType its own for good
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const vkmorph::Error& e) {
            raise(e);
        }
    });
    bindValues(m);
    bindObjects(m);
    m.def("version", &vkmorph::version, "The version of the library linked in, e.g. '0.1.0'.");
}
