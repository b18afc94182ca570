# libFuzzer targets (the `fuzz` preset: clang with -fsanitize=fuzzer,address,undefined).
# tools/fuzz runs each for a bounded time over its committed seeds and the bad-input corpus.
foreach(target Heightmap Scene Flight)
  add_executable(tessera_fuzz_${target} Fuzz${target}.cpp)
  target_link_options(tessera_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(tessera_fuzz_Heightmap PRIVATE tessera_terrain PkgConfig::OIIO tessera_warnings)
target_link_libraries(tessera_fuzz_Scene PRIVATE tessera_scene tessera_warnings)
target_link_libraries(tessera_fuzz_Flight PRIVATE tessera_bench tessera_warnings)
