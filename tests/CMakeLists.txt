find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2's main lives in one translation unit, compiled once.
add_library(vkmorph_catch_main OBJECT main.cpp)
target_link_libraries(vkmorph_catch_main PUBLIC Catch2::Catch2)

set(TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
# Classic meshes the project may not ship (data/models/CREDITS.md) are read from ../shared/models/real beside the
# project where it exists; the tests that need them are tagged [shared] and are left out without it.
set(SHARED_MODELS_DIR ${CMAKE_SOURCE_DIR}/../shared/models/real)
if(EXISTS ${SHARED_MODELS_DIR}/cow.obj)
  cmake_path(NORMAL_PATH SHARED_MODELS_DIR)
  set(TEST_SPEC "")
else()
  message(STATUS "vkmorph: no ../shared/models/real: the tests tagged [shared] are left out")
  set(SHARED_MODELS_DIR "")
  set(TEST_SPEC TEST_SPEC "~[shared]")
endif()
set(MODEL_DIRS VKMORPH_MODELS_DIR="${CMAKE_SOURCE_DIR}/data/models" VKMORPH_SHARED_MODELS_DIR="${SHARED_MODELS_DIR}")

# Test names ctest cannot register as they are: a ';' splits a name in two (each half then matches no test, and
# passes without running one), a leading '-' reads as an option. Refused when the build is configured.
file(GLOB_RECURSE VKMORPH_TEST_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS VKMORPH_TEST_CASE_SOURCES)
  file(STRINGS ${source} unregistrable REGEX "TEST_CASE\\(\"(-|[^\"]*;)")
  if(unregistrable)
    string(REPLACE ";" "\n" unregistrable "${unregistrable}")
    message(FATAL_ERROR "vkmorph: ${source}: a test name with a ';' or a leading '-', which ctest cannot run:\n"
                        "${unregistrable}")
  endif()
endforeach()

# Mesh tests: no Vulkan needed.
file(GLOB MESH_TEST_SOURCES CONFIGURE_DEPENDS mesh/*.cpp correspond/*.cpp)
add_executable(vkmorph_mesh_tests ${MESH_TEST_SOURCES})
target_include_directories(vkmorph_mesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkmorph_mesh_tests PRIVATE vkmorph_mesh vkmorph_catch_main)
target_compile_definitions(vkmorph_mesh_tests PRIVATE VKMORPH_TEST_DATA_DIR="${TEST_DATA_DIR}" ${MODEL_DIRS})
catch_discover_tests(vkmorph_mesh_tests TEST_PREFIX "mesh: " ${TEST_SPEC})

# Output and benchmark-report tests (frame sinks, Y4M, contact sheets, progress, statistics): no Vulkan calls, but they link the library they live in.
# The command line's own statistics and progress report are compiled in from src/cli/.
file(GLOB IO_TEST_SOURCES CONFIGURE_DEPENDS io/*.cpp bench/*.cpp)
add_executable(vkmorph_io_tests ${IO_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/src/cli/stats.cpp
               ${CMAKE_SOURCE_DIR}/src/cli/progress.cpp ${CMAKE_SOURCE_DIR}/src/cli/environment.cpp
               ${CMAKE_SOURCE_DIR}/src/cli/bench_report.cpp ${CMAKE_SOURCE_DIR}/src/cli/bench_run.cpp
               ${CMAKE_SOURCE_DIR}/src/cli/bench_volume.cpp
               ${CMAKE_SOURCE_DIR}/src/cli/option_values.cpp ${CMAKE_SOURCE_DIR}/src/cli/stream_probe.cpp
               ${CMAKE_SOURCE_DIR}/src/cli/text_input.cpp)
target_include_directories(vkmorph_io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkmorph_io_tests PRIVATE vkmorph_internal vkmorph_catch_main nlohmann_json::nlohmann_json)
catch_discover_tests(vkmorph_io_tests TEST_PREFIX "io: ")

# GPU tests: every one runs on the default Vulkan device (lavapipe in CI) under VK_LAYER_KHRONOS_validation with
# synchronization validation, and fails on any validation message.
file(GLOB GPU_TEST_SOURCES CONFIGURE_DEPENDS support/*.cpp gpu/*.cpp morph/*.cpp render/*.cpp cli/*.cpp)
add_executable(vkmorph_gpu_tests ${GPU_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/src/cli/option_values.cpp)
target_include_directories(vkmorph_gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkmorph_gpu_tests PRIVATE vkmorph_internal vkmorph_catch_main)
target_compile_definitions(vkmorph_gpu_tests PRIVATE
  VKMORPH_TEST_DATA_DIR="${TEST_DATA_DIR}"
  ${MODEL_DIRS}
  VKMORPH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  VKMORPH_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  VKMORPH_CLI_PATH="$<TARGET_FILE:vkmorph_cli>"
  VKMORPH_PEAK_RSS_PATH="$<TARGET_FILE:vkmorph_peak_rss>")
# A command's own peak memory, for the tests that bound it (tools/peak_rss.cpp says why a program of its own).
add_executable(vkmorph_peak_rss tools/peak_rss.cpp)
add_dependencies(vkmorph_gpu_tests vkmorph_cli vkmorph_peak_rss)
catch_discover_tests(vkmorph_gpu_tests TEST_PREFIX "gpu: " ${TEST_SPEC}
  PROPERTIES ENVIRONMENT "VK_LOADER_DEBUG=;VKMORPH_VALIDATE=1")

# The installed package, used by a project that is not vkmorph (find_package and pkg-config). Not in sanitizer
# builds: the consumer is an ordinary program and cannot link a library instrumented for ASan.
if(NOT VKMORPH_SANITIZE)
  add_test(NAME "package: install, find_package(vkmorph) and pkg-config from a separate project"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/check.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/package-check ${VKMORPH_PYTHON_EXECUTABLE})
  # The longest test by far (it builds the library again): started first, so that the others run beside it rather
  # than it alone at the end (ctest orders by COST where it has no timings of its own yet, as on a fresh clone).
  set_tests_properties("package: install, find_package(vkmorph) and pkg-config from a separate project"
                       PROPERTIES COST 10000)
endif()

# The Python module (-DVKMORPH_PYTHON=ON), through pytest.
if(VKMORPH_PYTHON AND NOT VKMORPH_SANITIZE)
  add_subdirectory(python)
endif()

# The README's library example, compiled as it stands there (it is the body of a function given the handles it uses).
file(READ ${CMAKE_SOURCE_DIR}/README.md README_TEXT)
string(REGEX MATCH "<!-- readme-api-example -->\n```cpp\n(.*)\n```\n<!-- /readme-api-example -->" README_MATCH "${README_TEXT}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "README.md: the library example between the readme-api-example markers is missing")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp
  "#include <vkmorph/vkmorph.hpp>\n"
  "void readmeExample(VkInstance instance, VkPhysicalDevice physicalDevice, VkDevice device, std::uint32_t queueFamily,\n"
  "                   VkQueue queue, VkCommandBuffer commandBuffer, VkImage image, VkImageView imageView) {\n"
  "${CMAKE_MATCH_1}\n}\n")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/README.md)
add_library(vkmorph_readme_example OBJECT ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
target_link_libraries(vkmorph_readme_example PRIVATE vkmorph)

# The layers of src/ point one way; the command line and the public header see only what they may.
add_test(NAME "layers: includes point down, the CLI sees only the public header, no getenv or flags in the library"
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check-layers.sh ${CMAKE_SOURCE_DIR})

# Animations, videos and the report page, read back by decoders that are not vkmorph's (Pillow, ffprobe, headless
# Chromium) from small Python scripts. Debian's python3 first: Pillow is its python3-pil.
find_program(VKMORPH_TEST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(VKMORPH_TEST_PYTHON python3)
add_test(NAME "anim: WebP, GIF, mp4 and webm read back by Pillow and ffprobe match the PNG frames"
         COMMAND ${VKMORPH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/anim/check_animations.py
                 $<TARGET_FILE:vkmorph_cli> ${CMAKE_CURRENT_BINARY_DIR}/output/anim)
add_test(NAME "anim: the report page loads in headless Chromium, self-contained, showing the animation and the sheet"
         COMMAND ${VKMORPH_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/anim/check_report.py
                 $<TARGET_FILE:vkmorph_cli> ${CMAKE_CURRENT_BINARY_DIR}/output/report)
set_tests_properties("anim: WebP, GIF, mp4 and webm read back by Pillow and ffprobe match the PNG frames"
                     "anim: the report page loads in headless Chromium, self-contained, showing the animation and the sheet"
                     PROPERTIES ENVIRONMENT "VK_LOADER_DEBUG=;VKMORPH_VALIDATE=1")
