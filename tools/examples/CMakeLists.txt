# Examples of the library API; both build with the project and run in the tests.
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
