# Examples of the library API (C++, and Python with -DVKMORPH_PYTHON=ON); they run in the tests.
add_executable(vkmorph_example_render_to_memory render_to_memory.cpp)
target_link_libraries(vkmorph_example_render_to_memory PRIVATE vkmorph::vkmorph)
add_executable(vkmorph_example_own_device own_device.cpp)
target_link_libraries(vkmorph_example_own_device PRIVATE vkmorph::vkmorph)

if(VKMORPH_BUILD_TESTS)
  set(models ${CMAKE_SOURCE_DIR}/data/models)
  add_test(NAME "example: render to memory"
           COMMAND vkmorph_example_render_to_memory ${models}/spot.obj ${models}/suzanne.obj
                   ${CMAKE_CURRENT_BINARY_DIR}/render_to_memory.png)
  add_test(NAME "example: render into the application's own image"
           COMMAND vkmorph_example_own_device ${models}/suzanne.obj ${models}/spot.obj)
  set_tests_properties("example: render to memory" "example: render into the application's own image"
                       PROPERTIES ENVIRONMENT VKMORPH_VALIDATE=1)
endif()

# The Python examples, with the module from the build tree (not in sanitizer builds: see tests/python).
if(VKMORPH_BUILD_TESTS AND VKMORPH_PYTHON AND NOT VKMORPH_SANITIZE)
  set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;VKMORPH_VALIDATE=1")
  add_test(NAME "example: python, a morph into numpy arrays and PNG files"
           COMMAND ${VKMORPH_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/render_morph.py ${models}/spot.obj
                   ${models}/suzanne.obj ${CMAKE_CURRENT_BINARY_DIR}/render_morph)
  add_test(NAME "example: python, a mesh built in numpy"
           COMMAND ${VKMORPH_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/numpy_mesh.py
                   ${CMAKE_CURRENT_BINARY_DIR}/numpy_mesh.png ${CMAKE_CURRENT_BINARY_DIR}/numpy_mesh.obj)
  set_tests_properties("example: python, a morph into numpy arrays and PNG files"
                       "example: python, a mesh built in numpy" PROPERTIES ENVIRONMENT "${python_env}")
endif()
