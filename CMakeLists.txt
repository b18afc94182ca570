cmake_minimum_required(VERSION 3.25)
project(Tessera LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# GL comes from libepoxy: GLFW must not pull in the system GL header.
add_compile_definitions(GLFW_INCLUDE_NONE)

option(TESSERA_WERROR "Treat warnings as errors" OFF)
option(TESSERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TESSERA_FUZZ "Build the libFuzzer targets (clang) instead of the tests" OFF)
# address,undefined finds memory errors; undefined alone lets the image decoders run at their own
# speed (under ASan, OpenEXR's allocations of sizes read from malformed headers cost ~10 ms each).
set(TESSERA_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the fuzz build")

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_package(glm REQUIRED)
# Debian's OpenImageIOConfig.cmake points at packages it does not depend on; its .pc file is sound.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(GDAL CONFIG REQUIRED)

add_library(tessera_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false overlaps in std::string concatenation at -O3 (GCC bug 105651).
target_compile_options(tessera_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${TESSERA_WERROR}>:-Werror>)
if(TESSERA_SANITIZE)
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++'s <regex> under the sanitizers.
  target_compile_options(tessera_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -Wno-maybe-uninitialized)
  target_link_options(tessera_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(TESSERA_FUZZ)
  # Coverage for libFuzzer in every module; the fuzz targets themselves link -fsanitize=fuzzer.
  target_compile_options(tessera_warnings INTERFACE -fsanitize=fuzzer-no-link,${TESSERA_FUZZ_SANITIZERS}
                         -fno-omit-frame-pointer)
  target_link_options(tessera_warnings INTERFACE -fsanitize=${TESSERA_FUZZ_SANITIZERS})
endif()

# One static library per engine folder.
function(tessera_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(tessera_${name} STATIC ${M_SOURCES})
  target_include_directories(tessera_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(tessera_${name} PUBLIC ${M_DEPS} PRIVATE tessera_warnings)
endfunction()

tessera_module(core SOURCES engine/core/Error.cpp engine/core/HugePages.cpp engine/core/Names.cpp
                        engine/core/ResidentMemory.cpp engine/core/ScratchMapping.cpp)
tessera_module(math
  SOURCES engine/math/Perspective.cpp engine/math/Camera.cpp engine/math/MatrixStack.cpp
  DEPS tessera_core glm::glm)
tessera_module(raster
  SOURCES engine/raster/Raster.cpp engine/raster/ElevationEncoding.cpp engine/raster/GeoReference.cpp
          engine/raster/GdalRaster.cpp engine/raster/ExrRaster.cpp engine/raster/VoidFill.cpp
          engine/raster/SourceAccess.cpp engine/raster/VrtSources.cpp engine/raster/BlockCache.cpp engine/raster/Imagery.cpp engine/raster/GdalOpen.cpp
          engine/raster/SourceCache.cpp
  DEPS tessera_core glm::glm GDAL::GDAL PkgConfig::OIIO)
tessera_module(terrain
  SOURCES engine/terrain/TessLevels.cpp engine/terrain/PrimitiveCount.cpp engine/terrain/Heightmap.cpp
          engine/terrain/ContainerCheck.cpp
          engine/terrain/PatchGrid.cpp engine/terrain/PatchTree.cpp engine/terrain/PatchSelection.cpp engine/terrain/LodPolicy.cpp engine/terrain/ErrorBounds.cpp
          engine/terrain/OverviewCamera.cpp engine/terrain/Rtin.cpp engine/terrain/RingPatterns.cpp
          engine/terrain/PatchBatch.cpp engine/terrain/TriangleStencils.cpp engine/terrain/Terrain.cpp engine/terrain/HeightStream.cpp
          engine/terrain/HeightPyramid.cpp engine/terrain/ErrorReference.cpp engine/terrain/DataMesh.cpp
          engine/terrain/KnobSearch.cpp engine/terrain/TriangleBudget.cpp
  DEPS tessera_core tessera_math tessera_raster)
# The measures' loops over a batch of patches vectorise only where GCC does not unroll and jam the
# loop over rows around them (GCC 12: 4x slower scalar code). The grid measure's lane loops are
# OpenMP simd loops besides: GCC 12 unrolled them into scalar code (a 768-texel level 33 -> 18 ms).
set_source_files_properties(engine/terrain/TriangleStencils.cpp PROPERTIES
  COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-fno-loop-unroll-and-jam>)
set_source_files_properties(engine/terrain/PatchBatch.cpp PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;$<$<CXX_COMPILER_ID:GNU>:-fno-loop-unroll-and-jam>;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
# The window residual's row maximum is an OpenMP simd reduction (no OpenMP runtime); Clang at -O1
# (the fuzz presets) leaves it scalar and would warn that it did.
set_source_files_properties(engine/terrain/ErrorBounds.cpp PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
tessera_module(gl
  SOURCES engine/gl/GlObject.cpp engine/gl/ContextInfo.cpp engine/gl/DebugOutput.cpp engine/gl/DriverResidency.cpp engine/gl/HeadlessContext.cpp
          engine/gl/ShaderSource.cpp engine/gl/Program.cpp engine/gl/OffscreenTarget.cpp engine/gl/PipelineQueries.cpp engine/gl/Window.cpp
  DEPS tessera_core PkgConfig::EPOXY PkgConfig::GLFW glm::glm ${CMAKE_DL_LIBS})
target_compile_definitions(tessera_gl PRIVATE TESSERA_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
tessera_module(render
  SOURCES engine/render/RenderKey.cpp engine/render/ProgramCache.cpp engine/render/TerrainRenderer.cpp engine/render/HeightTiles.cpp engine/render/HeightResidency.cpp
          engine/render/ImageryTexture.cpp
          engine/render/ImageFile.cpp engine/render/Accuracy.cpp engine/render/RingCapture.cpp engine/render/FramePlan.cpp
          engine/render/Supersample.cpp engine/render/LodInputs.cpp engine/render/Present.cpp engine/render/TableTexture.cpp
          engine/render/EffectParams.cpp engine/render/Particles.cpp engine/render/Meshes.cpp engine/render/ObjectPass.cpp
          engine/render/FrameTimeBudget.cpp
  DEPS tessera_gl tessera_terrain tessera_math PkgConfig::OIIO)

tessera_module(bench
  SOURCES engine/bench/EffectCost.cpp engine/bench/FlightPath.cpp engine/bench/Benchmark.cpp engine/bench/Popping.cpp engine/bench/Report.cpp
  DEPS tessera_render nlohmann_json::nlohmann_json)

tessera_module(scene SOURCES engine/scene/Scene.cpp engine/scene/Objects.cpp engine/scene/FrameSetup.cpp DEPS tessera_render PkgConfig::TOMLPP)

# Dear ImGui from Debian's libimgui-dev: the library, plus the GLFW and OpenGL 3 backends it ships as source.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(tessera_imgui STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(tessera_imgui SYSTEM PUBLIC /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(tessera_imgui PUBLIC PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})

tessera_module(fly
  SOURCES engine/fly/FlyCamera.cpp engine/fly/FlightRecorder.cpp engine/fly/FlySettings.cpp engine/fly/Hud.cpp
  DEPS tessera_bench tessera_imgui)

add_executable(tessera tessera/main.cpp tessera/CommandOptions.cpp tessera/RenderCommand.cpp tessera/BenchCommand.cpp
               tessera/FlyCommand.cpp tessera/PlanCommand.cpp tessera/StreamFeed.cpp)
# Each command keeps its options and run() in an anonymous namespace: no unity build here.
set_target_properties(tessera PROPERTIES UNITY_BUILD OFF)
target_link_libraries(tessera PRIVATE tessera_fly tessera_scene CLI11::CLI11 nlohmann_json::nlohmann_json tessera_warnings)

add_executable(tessera-make-heightmap tools/make_heightmap.cpp)
target_link_libraries(tessera-make-heightmap PRIVATE PkgConfig::OIIO tessera_warnings)

if(TESSERA_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
endif()
