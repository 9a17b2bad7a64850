# libFuzzer targets, built with clang and AddressSanitizer + UndefinedBehaviorSanitizer. Configure a build directory
# of their own with -DVKMORPH_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; tools/fuzz.sh does that, builds them and runs
# each for a bounded time.
#
#   vkmorph_fuzz_obj  bytes -> parseObj -> mesh checks -> correspondence with a small mesh
#   vkmorph_fuzz_ply  bytes -> readPly -> buildPolygonMesh -> mesh checks
#   vkmorph_fuzz_gltf bytes -> loadGltf (from memory) -> mesh checks, morph targets, animation weights
#   vkmorph_fuzz_job         bytes -> jobFromJson (a job file, a batch line) -> toJson round trip -> toRenderSettings
#   vkmorph_fuzz_weight_map  bytes -> weightMapFromText
#
# The code under test is compiled here with coverage instrumentation and the sanitizers: the mesh, loader and
# correspondence sources once for fuzz_obj, fuzz_ply and fuzz_gltf (an object library; no Vulkan involved), render_job.cpp for fuzz_job, which links the rest of
# the project's library as it is (job files name meshes and morph options, so the job code reaches into it).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VKMORPH_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(Debian: apt-get install clang libclang-rt-14-dev)")
endif()

set(VKMORPH_FUZZ_SANITIZERS address,undefined)
set(VKMORPH_FUZZ_COMPILE_OPTIONS
  -fsanitize=fuzzer-no-link,${VKMORPH_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(src ${CMAKE_SOURCE_DIR}/src)

# Meshes, their loaders and correspondence: everything fuzz_obj, fuzz_ply and fuzz_gltf reach, compiled once.
file(GLOB VKMORPH_FUZZ_MESH_SOURCES CONFIGURE_DEPENDS ${src}/core/*.cpp ${src}/mesh/*.cpp ${src}/correspond/*.cpp)
add_library(vkmorph_fuzz_mesh OBJECT ${VKMORPH_FUZZ_MESH_SOURCES})
target_include_directories(vkmorph_fuzz_mesh PUBLIC ${src})
target_compile_options(vkmorph_fuzz_mesh PUBLIC ${VKMORPH_FUZZ_COMPILE_OPTIONS})
target_link_libraries(vkmorph_fuzz_mesh PUBLIC glm::glm tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF
                                               meshoptimizer::meshoptimizer Eigen3::Eigen)

add_executable(vkmorph_fuzz_obj fuzz_obj.cpp)
target_link_libraries(vkmorph_fuzz_obj PRIVATE vkmorph_fuzz_mesh)
target_link_options(vkmorph_fuzz_obj PRIVATE -fsanitize=fuzzer,${VKMORPH_FUZZ_SANITIZERS})

# The PLY and glTF readers: one source, two targets.
foreach(target ply gltf)
  add_executable(vkmorph_fuzz_${target} fuzz_formats.cpp)
  if(target STREQUAL "gltf")
    target_compile_definitions(vkmorph_fuzz_${target} PRIVATE VKMORPH_FUZZ_GLTF)
  endif()
  target_link_libraries(vkmorph_fuzz_${target} PRIVATE vkmorph_fuzz_mesh)
  target_link_options(vkmorph_fuzz_${target} PRIVATE -fsanitize=fuzzer,${VKMORPH_FUZZ_SANITIZERS})
endforeach()

foreach(target job weight_map)
  add_executable(vkmorph_fuzz_${target} fuzz_${target}.cpp ${src}/cli/render_job.cpp ${src}/cli/option_values.cpp
                 ${src}/cli/environment.cpp ${src}/cli/text_input.cpp)
  target_include_directories(vkmorph_fuzz_${target} PRIVATE ${src})
  target_compile_options(vkmorph_fuzz_${target} PRIVATE ${VKMORPH_FUZZ_COMPILE_OPTIONS})
  target_link_libraries(vkmorph_fuzz_${target} PRIVATE vkmorph CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_link_options(vkmorph_fuzz_${target} PRIVATE -fsanitize=fuzzer,${VKMORPH_FUZZ_SANITIZERS})
endforeach()
