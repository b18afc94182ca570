# Unity builds (the presets' default, for the engine) stay off here: test files keep their fixtures
# in anonymous namespaces, which one merged file would clash.
set(CMAKE_UNITY_BUILD OFF)

include(GoogleTest)

# Per-test scratch directories under the build tree (tests/support/Scratch.h), and the main() of
# the binaries that need no GL context.
add_library(tessera_test_support STATIC support/Scratch.cpp)
target_include_directories(tessera_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_test_support PUBLIC GTest::gtest PRIVATE tessera_warnings)
target_compile_definitions(tessera_test_support PRIVATE TESSERA_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_library(tessera_test_main STATIC support/TestMain.cpp)
target_link_libraries(tessera_test_main PUBLIC tessera_test_support PRIVATE PkgConfig::OIIO tessera_warnings)

# Pure tests: no GL context.
add_executable(tessera_unit_tests
  unit/PerspectiveTest.cpp unit/CameraTest.cpp unit/MatrixStackTest.cpp
  unit/PrimitiveCountTest.cpp unit/HeightmapTest.cpp unit/PatchGridTest.cpp unit/LodPolicyTest.cpp
  unit/ErrorBoundsTest.cpp unit/FlightPathTest.cpp unit/FlyCameraTest.cpp unit/ShaderSourceTest.cpp
  unit/RenderKeyTest.cpp unit/SceneTest.cpp unit/AccuracyTest.cpp unit/ImageFileTest.cpp unit/ReportTest.cpp
  unit/KnobSearchTest.cpp unit/TriangleBudgetTest.cpp unit/ClearanceTest.cpp unit/FrameTimeBudgetTest.cpp unit/RtinTest.cpp unit/RasterTest.cpp unit/PatchTreeTest.cpp unit/FramePlanTest.cpp unit/HeightTilesTest.cpp unit/DataMeshTest.cpp unit/TriangleStencilsTest.cpp
  unit/HeightPyramidTest.cpp
  unit/SupersampleTest.cpp unit/ObjectsTest.cpp unit/SourceAccessTest.cpp unit/BlockCacheTest.cpp unit/HeightStreamTest.cpp)
target_link_libraries(tessera_unit_tests PRIVATE tessera_fly tessera_scene tessera_test_main tessera_warnings)
target_compile_definitions(tessera_unit_tests PRIVATE TESSERA_HEIGHTMAPS="${PROJECT_SOURCE_DIR}/heightmaps"
  TESSERA_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds" TESSERA_SHARED_HEIGHTMAPS="${PROJECT_SOURCE_DIR}/../shared/heightmaps"
  TESSERA_BAD_INPUT="${CMAKE_CURRENT_SOURCE_DIR}/data/bad")
gtest_discover_tests(tessera_unit_tests PROPERTIES LABELS unit)

# GL tests: a headless EGL context with KHR_debug; each test fails on any GL error.
add_executable(tessera_gl_tests
  gl/GlTestEnvironment.cpp gl/ContextGLTest.cpp gl/ProgramGLTest.cpp gl/PrimitiveCountGLTest.cpp
  gl/TerrainFrameGLTest.cpp gl/GoldenGLTest.cpp gl/ImageCompare.cpp gl/PolicyGLTest.cpp gl/BenchmarkGLTest.cpp
  gl/TestTerrain.cpp gl/RingCaptureGLTest.cpp gl/PlanGLTest.cpp gl/ContourAntialiasingGLTest.cpp gl/ImageryGLTest.cpp
  gl/ParticlesGLTest.cpp gl/ObjectsGLTest.cpp gl/TriangleBudgetGLTest.cpp gl/EdgesGLTest.cpp gl/NearPlaneGLTest.cpp)
target_link_libraries(tessera_gl_tests PRIVATE tessera_bench tessera_scene tessera_test_support tessera_warnings)
target_compile_definitions(tessera_gl_tests PRIVATE
  TESSERA_HEIGHTMAPS="${PROJECT_SOURCE_DIR}/heightmaps" TESSERA_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  TESSERA_SHARED_HEIGHTMAPS="${PROJECT_SOURCE_DIR}/../shared/heightmaps")
gtest_discover_tests(tessera_gl_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)

# Hard cases that must stay exact (ctest -L stability).
add_executable(tessera_stability_tests gl/GlTestEnvironment.cpp gl/TestTerrain.cpp gl/ImageCompare.cpp
  stability/Watertight.cpp stability/SharedEdgeGLTest.cpp stability/CommonEdgeGLTest.cpp stability/CameraGLTest.cpp
  stability/TerrainCasesGLTest.cpp stability/SoakGLTest.cpp stability/PoppingGLTest.cpp stability/ResidencyGLTest.cpp)
target_link_libraries(tessera_stability_tests PRIVATE tessera_bench tessera_scene tessera_test_support tessera_warnings)
target_compile_definitions(tessera_stability_tests PRIVATE TESSERA_HEIGHTMAPS="${PROJECT_SOURCE_DIR}/heightmaps"
  TESSERA_SHARED_HEIGHTMAPS="${PROJECT_SOURCE_DIR}/../shared/heightmaps")
gtest_discover_tests(tessera_stability_tests PROPERTIES LABELS stability DISCOVERY_TIMEOUT 60)

# The bad-input corpus through the command (ctest -L stability).
add_executable(tessera_bad_input_tests stability/BadInputTest.cpp)
target_link_libraries(tessera_bad_input_tests PRIVATE tessera_test_main tessera_warnings)
target_compile_definitions(tessera_bad_input_tests PRIVATE TESSERA_BINARY="$<TARGET_FILE:tessera>"
  TESSERA_BAD_INPUT="${CMAKE_CURRENT_SOURCE_DIR}/data/bad")
add_dependencies(tessera_bad_input_tests tessera)
gtest_discover_tests(tessera_bad_input_tests PROPERTIES LABELS stability)

# Heightmaps from a local server that each test starts (tests/support/http_server.py).
add_executable(tessera_network_tests network/NetworkTest.cpp)
target_link_libraries(tessera_network_tests PRIVATE tessera_raster tessera_test_main GDAL::GDAL nlohmann_json::nlohmann_json tessera_warnings)
target_compile_definitions(tessera_network_tests PRIVATE TESSERA_BINARY="$<TARGET_FILE:tessera>"
  TESSERA_HTTP_SERVER="${CMAKE_CURRENT_SOURCE_DIR}/support/http_server.py")
add_dependencies(tessera_network_tests tessera)
gtest_discover_tests(tessera_network_tests PROPERTIES LABELS network)

# The GLFW window: a real X display from Xvfb.
add_executable(tessera_window_tests window/WindowTest.cpp)
target_link_libraries(tessera_window_tests PRIVATE tessera_gl tessera_test_main tessera_warnings)
add_test(NAME window.tests COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:tessera_window_tests>)
set_tests_properties(window.tests PROPERTIES LABELS window)

# `tessera fly` in a real window under Xvfb, with scripted input.
add_executable(tessera_fly_tests window/FlyTest.cpp)
target_link_libraries(tessera_fly_tests PRIVATE tessera_bench tessera_test_main tessera_warnings)
target_compile_definitions(tessera_fly_tests PRIVATE TESSERA_BINARY="$<TARGET_FILE:tessera>"
  TESSERA_HEIGHTMAPS="${PROJECT_SOURCE_DIR}/heightmaps")
add_dependencies(tessera_fly_tests tessera)
add_test(NAME fly.tests COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:tessera_fly_tests>)
set_tests_properties(fly.tests PROPERTIES LABELS window)

# The command: exit statuses and messages for bad input, statistics keys.
add_test(NAME cli.render_checks
  COMMAND ${CMAKE_COMMAND} -DTESSERA=$<TARGET_FILE:tessera> -DHEIGHTMAPS=${PROJECT_SOURCE_DIR}/heightmaps
          -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RenderChecks.cmake)
set_tests_properties(cli.render_checks PROPERTIES LABELS cli)
