# The Python module's tests (pytest), one ctest entry per file, with the module from the build tree. Every GPU test
# runs under the validation layer (conftest.py). Not in sanitizer builds: the interpreter is not instrumented, and
# an extension built with ASan loads into it only with libasan preloaded.
file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test IN LISTS PYTHON_TESTS)
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME "python: ${name}"
           COMMAND ${VKMORPH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties("python: ${name}" PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;VK_LOADER_DEBUG=;VKMORPH_SOURCE_DIR=${CMAKE_SOURCE_DIR};VKMORPH_CLI=$<TARGET_FILE:vkmorph_cli>")
endforeach()
