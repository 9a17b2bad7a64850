# The Python module `vkmorph` (pybind11): the public API of <vkmorph/vkmorph.hpp>, frames as numpy arrays. It is
# built into ${CMAKE_BINARY_DIR}/python/vkmorph (PYTHONPATH=build/python imports it) and installed into
# lib/pythonX.Y/{site,dist}-packages under the install prefix. It links the static library (built with
# position-independent code), so the extension needs nothing of vkmorph installed.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's pybind11-dev and python3-numpy are the system interpreter's; a pyenv or virtualenv python3 earlier
  # on PATH lacks them. -DPython_EXECUTABLE=... chooses another.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the vkmorph module is built for")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(VKMORPH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/vkmorph)
# NO_EXTRAS: no link-time optimisation (it would double the module's link time) and no stripping.
pybind11_add_module(vkmorph_python MODULE NO_EXTRAS module.cpp values.cpp objects.cpp)
set_target_properties(vkmorph_python PROPERTIES OUTPUT_NAME _vkmorph LIBRARY_OUTPUT_DIRECTORY ${VKMORPH_PYTHON_DIR}
                                                CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Its own headers as "python/..."; of the library, only <vkmorph/vkmorph.hpp> (tools/check-layers.sh).
target_include_directories(vkmorph_python PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkmorph_python PRIVATE vkmorph)

# The pure-Python part and the type stubs beside the extension, in the build tree as installed.
set(VKMORPH_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file IN LISTS VKMORPH_PYTHON_FILES)
  configure_file(vkmorph/${file} ${VKMORPH_PYTHON_DIR}/${file} COPYONLY)
endforeach()

if(NOT DEFINED VKMORPH_PYTHON_INSTALL_DIR)
  # Where the interpreter looks under the prefix: Debian's dist-packages, else site-packages.
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(packages ${platlib} NAME)
  set(VKMORPH_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${packages})
endif()
set(VKMORPH_PYTHON_INSTALL_DIR ${VKMORPH_PYTHON_INSTALL_DIR} CACHE STRING
    "Where the vkmorph Python package is installed, relative to the prefix")
install(TARGETS vkmorph_python LIBRARY DESTINATION ${VKMORPH_PYTHON_INSTALL_DIR}/vkmorph)
list(TRANSFORM VKMORPH_PYTHON_FILES PREPEND vkmorph/)
install(FILES ${VKMORPH_PYTHON_FILES} DESTINATION ${VKMORPH_PYTHON_INSTALL_DIR}/vkmorph)
# For the tests and examples, which run the module with this interpreter.
set(VKMORPH_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
