cmake_minimum_required(VERSION 3.25)
project(vkmorph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Tests: on in a top-level build, off where vkmorph is a subproject of another.
option(VKMORPH_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(VKMORPH_WERROR "Treat compiler warnings as errors" OFF)
option(VKMORPH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Unity build: each target compiles its files in batches of eight, so the headers every file includes (the C++
# library, GLM, Vulkan, Catch2) are compiled once a batch (docs/design.md, "Build time", has the figures). Off, each
# file compiles alone (an edit recompiles one file, and a file that misses an include fails on its own).
# Files of one target keep their own helpers in anonymous namespaces under names no other file of it uses.
option(VKMORPH_UNITY_BUILD "Compile each target's files in batches (a unity build)" ON)
set(CMAKE_UNITY_BUILD ${VKMORPH_UNITY_BUILD})
if(NOT DEFINED CMAKE_UNITY_BUILD_BATCH_SIZE)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
option(VKMORPH_PYTHON "Build the Python module (pybind11; src/python)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebpmux libwebp)
find_package(GIF 5 REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Designated initialisers leave the other members zero on purpose; GCC 12 warns about that anyway.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
if(VKMORPH_WERROR)
  add_compile_options(-Werror)
endif()
if(VKMORPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Shaders: GLSL -> SPIR-V at build time, embedded as uint32_t arrays (glslangValidator --vn) ---------------
set(SHADER_SOURCES
  shaders/morph.comp
  shaders/morph_reference.comp
  shaders/normals.comp
  shaders/cull.comp
  shaders/cull_split.comp
  shaders/volume.comp
  shaders/surface.vert
  shaders/surface.frag
  shaders/gouraud.vert
  shaders/gouraud.frag
  shaders/overlay.vert
  shaders/overlay.frag
  shaders/line.vert
  shaders/line.frag
  shaders/crast_raster.comp
  shaders/crast_resolve.vert
  shaders/crast_resolve.frag
  shaders/vis_resolve.frag)
set(SHADER_HEADERS)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated/shaders)
foreach(src IN LISTS SHADER_SOURCES)
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" var ${name})
  set(out ${CMAKE_BINARY_DIR}/generated/shaders/${name}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.3 -I${CMAKE_SOURCE_DIR}/shaders
            --vn spv_${var} -o ${out} ${CMAKE_SOURCE_DIR}/${src}
    DEPENDS ${CMAKE_SOURCE_DIR}/${src} ${CMAKE_SOURCE_DIR}/shaders/shared.h ${CMAKE_SOURCE_DIR}/shaders/cull.glsl
    COMMENT "Compiling ${src} to SPIR-V"
    VERBATIM)
  list(APPEND SHADER_HEADERS ${out})
endforeach()
add_custom_target(vkmorph_shaders DEPENDS ${SHADER_HEADERS})

# --- The library --------------------------------------------------------------------------------------------
# Layers, each knowing only those below it: core (plain value types), mesh and correspond (no Vulkan), gpu (no
# meshes), morph (CPU-side segments and timing), render (every device pass), io (outputs), vkmorph (the public API).
# tools/check-layers.sh checks the includes.
# Meshes and correspondence: an object library of its own so that their tests build without the GPU code.
file(GLOB VKMORPH_MESH_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/mesh/*.cpp src/correspond/*.cpp)
add_library(vkmorph_mesh OBJECT ${VKMORPH_MESH_SOURCES})
# tinygltf's header (8,000 lines) is compiled in this one file, alone rather than in a unity batch.
set_source_files_properties(src/mesh/gltf_loader.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(vkmorph_mesh PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkmorph_mesh PUBLIC glm::glm
                                   PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer Eigen3::Eigen)
# Vulkan clip space (depth in [0, 1]) inside the library only: nothing of it reaches an application.
target_compile_definitions(vkmorph_mesh PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE)
set_target_properties(vkmorph_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                              VISIBILITY_INLINES_HIDDEN ON)

# The installed header: src/vkmorph/vkmorph.hpp with the core headers it includes written in place, so that an
# application sees <vkmorph/vkmorph.hpp> and nothing else.
set(VKMORPH_PUBLIC_HEADER ${CMAKE_BINARY_DIR}/include/vkmorph/vkmorph.hpp)
set(VKMORPH_CORE_HEADERS src/core/error.h src/core/image.h src/core/settings.h src/core/report.h)
add_custom_command(
  OUTPUT ${VKMORPH_PUBLIC_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${VKMORPH_PUBLIC_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/amalgamate.cmake
  DEPENDS src/vkmorph/vkmorph.hpp ${VKMORPH_CORE_HEADERS} cmake/amalgamate.cmake
  COMMENT "Writing the public header include/vkmorph/vkmorph.hpp"
  VERBATIM)
add_custom_target(vkmorph_public_header DEPENDS ${VKMORPH_PUBLIC_HEADER})

file(GLOB VKMORPH_LIB_SOURCES CONFIGURE_DEPENDS
  src/gpu/*.cpp src/morph/*.cpp src/render/*.cpp src/io/*.cpp src/vkmorph/*.cpp)
add_library(vkmorph ${VKMORPH_LIB_SOURCES} $<TARGET_OBJECTS:vkmorph_mesh>)
add_library(vkmorph::vkmorph ALIAS vkmorph)
add_dependencies(vkmorph vkmorph_shaders vkmorph_public_header)
include(GNUInstallDirs)
# What an application sees, in the build tree as installed: the one header. The library's own code sees every
# layer of the source tree.
target_include_directories(vkmorph BEFORE
  PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated ${CMAKE_SOURCE_DIR}/shaders)
target_include_directories(vkmorph
  PUBLIC $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(vkmorph PRIVATE VKMORPH_VERSION_STRING="${PROJECT_VERSION}" GLM_FORCE_DEPTH_ZERO_TO_ONE)
# A shared library exports the public API only, under a versioned SONAME (libvkmorph.so.0.1 while 0.x: the minor
# version is the ABI's; from 1.0 the major).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(VKMORPH_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(VKMORPH_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(vkmorph PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${VKMORPH_SOVERSION}
                                         CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                         POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vkmorph
  PUBLIC Vulkan::Vulkan
  PRIVATE glm::glm tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer PkgConfig::SPNG PkgConfig::WEBP GIF::GIF)

# The library with every layer's headers, for the tests of its internals (not installed).
add_library(vkmorph_internal INTERFACE)
target_link_libraries(vkmorph_internal INTERFACE vkmorph vkmorph_mesh)
target_include_directories(vkmorph_internal INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/shaders
                                                      ${CMAKE_BINARY_DIR}/generated)

# --- The command-line tool: a client of the public API ----------------------------------------------------------
file(GLOB VKMORPH_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(vkmorph_cli ${VKMORPH_CLI_SOURCES})
# Batches of six: each file instantiates much of CLI11 and nlohmann-json, and a batch does that once (a first
# build's compile time of the executable goes from about 125 to 40 CPU seconds).
set_target_properties(vkmorph_cli PROPERTIES OUTPUT_NAME vkmorph UNITY_BUILD_BATCH_SIZE 6)
# Its own headers as "cli/..."; of the library, only <vkmorph/vkmorph.hpp> (tools/check-layers.sh).
target_include_directories(vkmorph_cli PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkmorph_cli PRIVATE vkmorph CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(vkmorph_cli PRIVATE VKMORPH_VERSION_STRING="${PROJECT_VERSION}")

# --- The Python module: a client of the public API -----------------------------------------------------------
if(VKMORPH_PYTHON)
  add_subdirectory(src/python)
endif()

# --- Tests --------------------------------------------------------------------------------------------------
if(VKMORPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tools/examples)
add_subdirectory(tools/reports)

# --- Installation: library, header, the executable, a CMake package and a pkg-config file --------------------
include(CMakePackageConfigHelpers)
install(TARGETS vkmorph EXPORT vkmorphTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS vkmorph_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${VKMORPH_PUBLIC_HEADER} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vkmorph)
install(EXPORT vkmorphTargets NAMESPACE vkmorph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkmorph)
if(BUILD_SHARED_LIBS)
  set(BUILD_SHARED_LIBS_BOOL TRUE)
else()
  set(BUILD_SHARED_LIBS_BOOL FALSE)
endif()
configure_package_config_file(cmake/vkmorphConfig.cmake.in ${CMAKE_BINARY_DIR}/vkmorphConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkmorph)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/vkmorphConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/vkmorphConfig.cmake ${CMAKE_BINARY_DIR}/vkmorphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkmorph)
# The .pc file finds its prefix from where it lies, so an installation can be moved (or made with --prefix).
file(RELATIVE_PATH PC_PREFIX_FROM_PCFILEDIR /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
# A static library lists what it needs on Libs itself, so that `pkg-config --libs vkmorph` links as it stands.
if(BUILD_SHARED_LIBS)
  set(PC_LIBS_EXTRA "")
  set(PC_REQUIRES_PRIVATE "spng libwebpmux libwebp")
else()
  set(PC_LIBS_EXTRA "-lspng -lwebpmux -lwebp -lgif -ltinyobjloader -ltinygltf -lmeshoptimizer")
  set(PC_REQUIRES_PRIVATE "")
endif()
configure_file(cmake/vkmorph.pc.in ${CMAKE_BINARY_DIR}/vkmorph.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/vkmorph.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(VKMORPH_FUZZ)
  add_subdirectory(tools/fuzz)
endif()
