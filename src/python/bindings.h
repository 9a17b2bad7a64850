// The Python module's shared pieces: what the translation units of src/python/ hand each other. The module binds
// the public API (<vkmorph/vkmorph.hpp>) and nothing else of the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "vkmorph/vkmorph.hpp"

namespace vkmorph::python {

namespace py = pybind11;

// An Engine as Python holds it: shared by the Renderers made with it (they need it alive), with the lock that
// keeps two Python threads from using its device at once. Device work takes the lock only after the GIL is
// released, never the other way round, so a thread waiting for the device never holds up the interpreter.
struct EngineHandle {
    explicit EngineHandle(const DeviceOptions& options) : engine(options) {}
    Engine engine;
    std::mutex device;
};

// The types of the settings and results (values.cpp) and of the objects (objects.cpp).
void bindValues(py::module_& m);
void bindObjects(py::module_& m);

// An Input Error about one argument ("positions: ..."), raised in Python as vkmorph.Error.
[[noreturn]] void argumentError(const std::string& argument, const std::string& problem);

// A frame as an H x W x 4 uint8 array that owns the image's pixels (no copy).
py::array frameArray(RgbaImage&& image);
// An H x W x 4 uint8 array (anything numpy takes as one) as a frame (a copy: the C++ API takes an RgbaImage).
RgbaImage imageFromArray(const py::handle& array, const char* argument);

// A read-only rows x columns view of `data`, kept alive by `owner` (an empty array when there are no rows).
template <class T>
py::array viewOf(const T* data, std::size_t rows, std::size_t columns, const py::handle& owner) {
    if (rows == 0) return py::array_t<T>(std::vector<py::ssize_t>{0, py::ssize_t(columns)});
    py::array_t<T> view({py::ssize_t(rows), py::ssize_t(columns)},
                        {py::ssize_t(columns * sizeof(T)), py::ssize_t(sizeof(T))}, data, owner);
    py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return view;
}

} // namespace vkmorph::python
