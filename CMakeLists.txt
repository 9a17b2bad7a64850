cmake_minimum_required(VERSION 3.25)
project(vkmorph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VKMORPH_BUILD_TESTS "Build the test suite" ON)
option(VKMORPH_WERROR "Treat compiler warnings as errors" OFF)
option(VKMORPH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
# Vulkan clip space: depth in [0, 1].
add_compile_definitions(GLM_FORCE_DEPTH_ZERO_TO_ONE)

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
  shaders/normals.comp
  shaders/cull.comp
  shaders/surface.vert
  shaders/surface.frag
  shaders/gouraud.vert
  shaders/gouraud.frag
  shaders/overlay.vert
  shaders/overlay.frag
  shaders/line.vert
  shaders/line.frag)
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
    DEPENDS ${CMAKE_SOURCE_DIR}/${src} ${CMAKE_SOURCE_DIR}/shaders/shared.h
    COMMENT "Compiling ${src} to SPIR-V"
    VERBATIM)
  list(APPEND SHADER_HEADERS ${out})
endforeach()
add_custom_target(vkmorph_shaders DEPENDS ${SHADER_HEADERS})

# --- The library --------------------------------------------------------------------------------------------
# Meshes and correspondence (no Vulkan): an object library of its own so that their tests build without the GPU code.
file(GLOB VKMORPH_MESH_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/mesh/*.cpp src/correspond/*.cpp)
add_library(vkmorph_mesh OBJECT ${VKMORPH_MESH_SOURCES})
target_include_directories(vkmorph_mesh PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vkmorph_mesh PUBLIC glm::glm PRIVATE tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer)
set_target_properties(vkmorph_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB VKMORPH_LIB_SOURCES CONFIGURE_DEPENDS
  src/gpu/*.cpp src/morph/*.cpp src/render/*.cpp src/io/*.cpp src/vkmorph/*.cpp src/bench/*.cpp)
add_library(vkmorph STATIC ${VKMORPH_LIB_SOURCES} $<TARGET_OBJECTS:vkmorph_mesh>)
add_library(vkmorph::vkmorph ALIAS vkmorph)
add_dependencies(vkmorph vkmorph_shaders)
include(GNUInstallDirs)
target_include_directories(vkmorph
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/shaders>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vkmorph>
  PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(vkmorph PRIVATE VKMORPH_VERSION_STRING="${PROJECT_VERSION}")
# vkmorph_mesh's objects are inside libvkmorph.a; only the build tree links it for its usage requirements.
target_link_libraries(vkmorph
  PUBLIC $<BUILD_INTERFACE:vkmorph_mesh> Vulkan::Vulkan glm::glm
  PRIVATE tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer PkgConfig::SPNG)
target_compile_definitions(vkmorph PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE)

# --- The command-line tool ----------------------------------------------------------------------------------
file(GLOB VKMORPH_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(vkmorph_cli ${VKMORPH_CLI_SOURCES})
set_target_properties(vkmorph_cli PROPERTIES OUTPUT_NAME vkmorph)
target_link_libraries(vkmorph_cli PRIVATE vkmorph CLI11::CLI11)
target_compile_definitions(vkmorph_cli PRIVATE VKMORPH_VERSION_STRING="${PROJECT_VERSION}")

# --- Tests --------------------------------------------------------------------------------------------------
if(VKMORPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tools/examples)

# --- Installation: library, headers, the executable, a CMake package and a pkg-config file -------------------
include(CMakePackageConfigHelpers)
install(TARGETS vkmorph EXPORT vkmorphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS vkmorph_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public header vkmorph/vkmorph.hpp includes a few plain headers beside it (error, image, mesh, settings):
# the source tree's headers are installed as they are laid out, under include/vkmorph/.
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vkmorph
        FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp" PATTERN "cli" EXCLUDE)
install(FILES shaders/shared.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vkmorph)
install(EXPORT vkmorphTargets NAMESPACE vkmorph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkmorph)
configure_package_config_file(cmake/vkmorphConfig.cmake.in ${CMAKE_BINARY_DIR}/vkmorphConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkmorph)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/vkmorphConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/vkmorphConfig.cmake ${CMAKE_BINARY_DIR}/vkmorphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkmorph)
# The .pc file finds its prefix from where it lies, so an installation can be moved (or made with --prefix).
file(RELATIVE_PATH PC_PREFIX_FROM_PCFILEDIR /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(cmake/vkmorph.pc.in ${CMAKE_BINARY_DIR}/vkmorph.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/vkmorph.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(VKMORPH_FUZZ)
  add_subdirectory(tools/fuzz)
endif()
