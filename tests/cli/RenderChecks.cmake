# `tessera render` end to end: a frame with statistics, the shipped scene's plan, the same frame
# from options and from a scene file, and the exit status and message of each kind of bad input.
# Run with -DTESSERA=... -DHEIGHTMAPS=... -DSCRATCH=... ; the work folder is this run's own (ctest
# may run two builds' checks at once), removed on success and kept, with its path printed, on failure.
string(TIMESTAMP stamp "%Y%m%d%H%M%S%f")
string(RANDOM LENGTH 6 salt)
set(WORK ${SCRATCH}/cli.render_checks-${stamp}-${salt})
file(MAKE_DIRECTORY ${WORK})
set(HILLS ${HEIGHTMAPS}/hills_257.png --height-scale 0.02 --texel-size 30)
# The LOD these checks were written against, before every command defaulted to error-bounded LOD
# over the 12-texel tree: culled distance LOD on one level of 64-texel patches.
set(DISTANCE64 --policy distance --spacing fractional_odd --patch-texels 64 --patch-levels 1)
set(ENV{TMPDIR} ${WORK})  # where a map past its memory budget is mapped from

macro(fail text)
  message(FATAL_ERROR "${text}\nscratch directory kept: ${WORK}")
endmacro()

function(expect_run status message)
  execute_process(COMMAND ${TESSERA} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL status)
    fail("tessera ${ARGN}: exit ${rc}, expected ${status}\nstdout: ${out}\nstderr: ${err}")
  endif()
  string(FIND "${out}${err}" "${message}" found)
  if(found EQUAL -1)
    fail("tessera ${ARGN}: output lacks '${message}'\nstdout: ${out}\nstderr: ${err}")
  endif()
  message(STATUS "ok: exit ${status}, '${message}'")
endfunction()

# A frame, its statistics with every documented key, and the measured count equal to the prediction.
expect_run(0 "wrote ${WORK}/frame.png" render --heightmap ${HILLS} --size 160x120 --msaa 0 ${DISTANCE64}
           --out ${WORK}/frame.png --exr ${WORK}/frame.exr --stats ${WORK}/frame.json)
file(READ ${WORK}/frame.json stats)
foreach(key patches primitives_generated primitives_predicted primitives_predicted_cpu tes_invocations tcs_patches gpu_ms)
  string(JSON value ERROR_VARIABLE missing GET "${stats}" ${key})
  if(missing)
    fail("statistics lack '${key}': ${stats}")
  endif()
endforeach()
string(JSON generated GET "${stats}" primitives_generated)
string(JSON predicted GET "${stats}" primitives_predicted)
if(NOT generated EQUAL predicted OR generated LESS 1)
  fail("primitives_generated ${generated} != primitives_predicted ${predicted}")
endif()
if(NOT EXISTS ${WORK}/frame.exr)
  fail("no EXR written")
endif()
string(JSON bounds GET "${stats}" preprocessing bounds)
if(NOT bounds STREQUAL "patch bounds")  # culling reads them; distance LOD needs no error tables
  fail("a culled distance frame built '${bounds}'")
endif()

# The same frame with its heights tiled past 64 texels: 5 x 5 tiles of 53, reported, and the
# primitives still as predicted; without tiles the statistics say null.
string(JSON tiles TYPE "${stats}" preprocessing height_tiles)
if(NOT tiles STREQUAL "NULL")
  fail("one texture reported as tiles (${tiles})")
endif()
expect_run(0 "wrote ${WORK}/tiled.json" render --heightmap ${HILLS} --size 160x120 --msaa 0 --texture-limit 64
           ${DISTANCE64} --out ${WORK}/tiled.png --stats ${WORK}/tiled.json)
file(READ ${WORK}/tiled.json tiled)
string(JSON tiledGenerated GET "${tiled}" primitives_generated)
string(JSON tiledPredicted GET "${tiled}" primitives_predicted)
string(JSON tileSide GET "${tiled}" preprocessing height_tiles side 0)
string(JSON tileCount GET "${tiled}" preprocessing height_tiles count 1)
if(NOT tiledGenerated EQUAL generated OR NOT tiledPredicted EQUAL generated OR NOT tileSide EQUAL 53 OR NOT tileCount EQUAL 5)
  fail("tiled frame: ${tiledGenerated} generated, ${tiledPredicted} predicted (one texture: ${generated}), tiles ${tileSide} x ${tileCount}")
endif()
expect_run(2 "--texture-limit: Value 1 not in range" render --heightmap ${HILLS} --texture-limit 1 --out ${WORK}/no.png)

# A height budget of three of the four tiles of 129 (199,692 bytes): the heights resident by view,
# reported, the primitives as predicted; the pyramid above them reported too; the map, past the
# budget, out of core. Without a tree it is refused by name.
expect_run(0 "heights resident by view: 3 of the map's 4 tiles of 129^2 texels (199692 bytes)" render --heightmap ${HILLS} --size 160x120 --msaa 0 --texture-limit 129
           --patch-texels 64 --patch-levels 0 --height-budget 0.2 --out ${WORK}/budget.png --stats ${WORK}/budget.json)
file(READ ${WORK}/budget.json budget)
string(JSON budgetGenerated GET "${budget}" primitives_generated)
string(JSON budgetPredicted GET "${budget}" primitives_predicted_cpu)
string(JSON slots GET "${budget}" preprocessing height_residency slots)
string(JSON residentTiles GET "${budget}" preprocessing height_residency tiles)
string(JSON pyramidTiles GET "${budget}" preprocessing height_pyramid tiles)
string(JSON outOfCore GET "${budget}" preprocessing map_out_of_core)
if(NOT budgetGenerated EQUAL budgetPredicted OR NOT slots EQUAL 3 OR NOT residentTiles EQUAL 4 OR pyramidTiles LESS 1
   OR NOT outOfCore)
  fail("budget frame: ${budgetGenerated} generated, ${budgetPredicted} predicted, ${slots} slots of ${residentTiles} tiles, "
       "pyramid ${pyramidTiles}, out of core ${outOfCore}")
endif()
expect_run(2 "samples the height pyramid" render --heightmap ${HILLS} --texture-limit 129 --height-budget 0.2 --out ${WORK}/no.png)

# An error-bounded frame over a tree reports the tables it built, their time and their memory.
expect_run(0 "wrote ${WORK}/bounded.json" render --heightmap ${HILLS} --size 160x120 --msaa 0 --policy error-bounded
           --knob 2 --spacing equal --patch-texels 16 --patch-levels 0 --out ${WORK}/bounded.png --stats ${WORK}/bounded.json)
file(READ ${WORK}/bounded.json stats)
string(JSON bounds GET "${stats}" preprocessing bounds)
string(JSON boundsMs GET "${stats}" preprocessing bounds_ms)
string(JSON boundsBytes GET "${stats}" preprocessing bounds_bytes)
string(JSON levels GET "${stats}" preprocessing patch_levels)
if(NOT bounds STREQUAL "error tables with exact rings" OR NOT boundsMs GREATER 0 OR boundsBytes LESS 1000000 OR NOT levels EQUAL 5)
  fail("error-bounded preprocessing: '${bounds}', ${boundsMs} ms, ${boundsBytes} bytes, ${levels} levels")
endif()
# The most it held while built counts the tables it keeps (their pages are all touched); the map is
# 257^2 floats. Null only where /proc/self/clear_refs cannot reset the peak.
string(JSON mapBytes GET "${stats}" preprocessing map_bytes)
string(JSON peakType TYPE "${stats}" preprocessing bounds_peak_bytes)
string(JSON peakBytes GET "${stats}" preprocessing bounds_peak_bytes)
if(NOT mapBytes EQUAL 264196 OR (NOT peakType STREQUAL "NULL" AND peakBytes LESS boundsBytes))
  fail("error-bounded preprocessing: map ${mapBytes} bytes, peak ${peakBytes} bytes for tables of ${boundsBytes}")
endif()

# The same frame under a triangle budget of a third of its own: the knob gives way, the bound it
# reports is the knob drawn, and the generated triangles are the predicted ones, within the budget.
string(JSON own GET "${stats}" primitives_generated)
string(JSON ownBinding GET "${stats}" binding)
string(JSON ownBound GET "${stats}" error_bound_px)
if(NOT ownBinding STREQUAL "knob" OR NOT ownBound EQUAL 2)
  fail("an unbudgeted frame is bound by '${ownBinding}' at ${ownBound} px")
endif()
math(EXPR third "${own} / 3")
expect_run(0 "wrote ${WORK}/held.json" render --heightmap ${HILLS} --size 160x120 --msaa 0 --policy error-bounded
           --knob 2 --spacing equal --patch-texels 16 --patch-levels 0 --triangle-budget ${third} --out ${WORK}/held.png
           --stats ${WORK}/held.json)
file(READ ${WORK}/held.json held)
string(JSON heldGenerated GET "${held}" primitives_generated)
string(JSON heldPredicted GET "${held}" primitives_predicted)
string(JSON heldBinding GET "${held}" binding)
string(JSON heldBound GET "${held}" error_bound_px)
string(JSON heldKnob GET "${held}" knob)
string(COMPARE EQUAL "${heldBinding}" budget byBudget)  # if() would read "budget" as the variable above
if(NOT byBudget OR heldGenerated GREATER third OR NOT heldGenerated EQUAL heldPredicted
   OR NOT heldBound GREATER 2 OR NOT heldBound EQUAL heldKnob)
  fail("under a budget of ${third}: ${heldGenerated} generated, ${heldPredicted} predicted, '${heldBinding}' at ${heldBound} px")
endif()
# A budget below the coarsest frame is refused, naming the budget and the least the frame draws.
expect_run(2 "triangle budget 3 is below this frame's least" render --heightmap ${HILLS} --size 160x120 --msaa 0
           --policy error-bounded --triangle-budget 3 --out ${WORK}/no.png)
expect_run(2 "--knob 0.0001 is outside error-bounded's max error (px) range 0.001..1e+06" render --heightmap ${HILLS}
           --policy error-bounded --knob 0.0001 --out ${WORK}/no.png)

# Supersampling draws at 2x and resolves to the output size, with the same triangles: LOD is the
# output's (edge-pixels, whose levels follow the viewport, would double them if it saw the 2x).
foreach(n 1 2)
  expect_run(0 "wrote ${WORK}/super${n}.png" render --heightmap ${HILLS} --size 160x120 --msaa 0 --policy edge-pixels
             --knob 4 --supersample ${n} --out ${WORK}/super${n}.png --stats ${WORK}/super${n}.json)
  file(READ ${WORK}/super${n}.json superStats)
  string(JSON superGenerated${n} GET "${superStats}" primitives_generated)
endforeach()
if(NOT superGenerated2 EQUAL superGenerated1)
  fail("supersampling changed the triangles: ${superGenerated2} against ${superGenerated1}")
endif()
file(READ ${WORK}/super2.png header LIMIT 24 HEX)
string(SUBSTRING "${header}" 32 16 size)
if(NOT size STREQUAL "000000a000000078")
  fail("the supersampled PNG is not 160x120 (IHDR size ${size})")
endif()

# The shipped scene's frame plan: every documented key, and the terrain pass drawn by its program.
expect_run(0 "wrote ${WORK}/plan.json" plan --scene ${HEIGHTMAPS}/hills_257.toml --out ${WORK}/plan.json)
file(READ ${WORK}/plan.json plan)
foreach(key programs targets buffers simulation passes)
  string(JSON type ERROR_VARIABLE missing TYPE "${plan}" ${key})
  if(missing OR NOT type STREQUAL "ARRAY")
    fail("the plan lacks the array '${key}': ${plan}")
  endif()
endforeach()
string(JSON pass GET "${plan}" passes 0 name)
string(JSON program GET "${plan}" passes 0 program)
string(JSON programName GET "${plan}" programs 0 name)
string(JSON key GET "${plan}" programs 0 key)
string(JSON control GET "${plan}" programs 0 defines tess_control)
string(JSON bytes GET "${plan}" buffers 0 bytes)
string(JSON samples GET "${plan}" targets 2 samples)
if(NOT pass STREQUAL "terrain" OR NOT program STREQUAL programName OR NOT key STREQUAL "phong/fractional_odd/error-bounded+culling"
   OR NOT control MATCHES "EFFECT_CULLING" OR NOT bytes EQUAL 264196 OR NOT samples EQUAL 4)
  fail("unexpected plan: ${plan}")
endif()

# The same frame from the options and from a scene file that names only what the options name:
# the two paths share every default (fov and culling included), so the files are byte-identical.
# Low over the map, looking across it, so that culling removes the patches behind the camera.
expect_run(0 "wrote ${WORK}/options_same.png" render --heightmap ${HILLS} --size 160x120 --msaa 0
           --eye 1000,800,1000 --target 7000,300,7000 --out ${WORK}/options_same.png --stats ${WORK}/options_same.json)
file(WRITE ${WORK}/same.toml "tessera_scene = 1\n[terrain]\nheightmap = '${HEIGHTMAPS}/hills_257.png'\n"
     "height_scale = 0.02\ntexel_size = 30.0\n[camera]\neye = [1000, 800, 1000]\ntarget = [7000, 300, 7000]\n"
     "[render]\nwidth = 160\nheight = 120\nmsaa = 0\n")
expect_run(0 "wrote ${WORK}/scene_same.png" render --scene ${WORK}/same.toml --out ${WORK}/scene_same.png
           --stats ${WORK}/scene_same.json)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/options_same.png ${WORK}/scene_same.png
                RESULT_VARIABLE differ)
if(differ)
  fail("the scene file and the options with the same values render different frames")
endif()
file(READ ${WORK}/options_same.json stats)
file(READ ${WORK}/scene_same.json scene_stats)
string(JSON culled_options GET "${stats}" patches_culled)
string(JSON culled_scene GET "${scene_stats}" patches_culled)
if(NOT culled_options EQUAL culled_scene OR culled_options LESS 1)
  fail("patches culled: ${culled_options} from the options, ${culled_scene} from the scene (both should cull)")
endif()

# Bad input: exit 2 and a message naming the file or value.
file(WRITE ${WORK}/text.png "not an image\n")
file(WRITE ${WORK}/empty.png "")
expect_run(2 "heightmap '${WORK}/missing.png': no such file" render --heightmap ${WORK}/missing.png --out ${WORK}/x.png)
expect_run(2 "heightmap '${WORK}/text.png': not a readable image" render --heightmap ${WORK}/text.png --out ${WORK}/x.png)
expect_run(2 "heightmap '${WORK}/empty.png': file is empty" render --heightmap ${WORK}/empty.png --out ${WORK}/x.png)
execute_process(COMMAND head -c 20000 ${HEIGHTMAPS}/hills_257.png OUTPUT_FILE ${WORK}/truncated.png)
execute_process(COMMAND oiiotool --pattern constant:color=nan 4x3 1 -d float -o ${WORK}/nan.tif)
execute_process(COMMAND oiiotool --pattern constant:color=0.5 1x1 1 -d uint16 -o ${WORK}/one.png)
expect_run(2 "heightmap '${WORK}/truncated.png': truncated or corrupt" render --heightmap ${WORK}/truncated.png)
expect_run(2 "heightmap '${WORK}/nan.tif': 12 NaN or infinite samples, the first at column 0, row 0" render --heightmap ${WORK}/nan.tif)
expect_run(2 "heightmap '${WORK}/one.png': size 1x1 is too small" render --heightmap ${WORK}/one.png)
expect_run(2 "--size '0x10' is not WIDTHxHEIGHT" render --heightmap ${HILLS} --size 0x10)
expect_run(2 "--eye '1,2' is not three finite numbers" render --heightmap ${HILLS} --eye 1,2)
expect_run(2 "--shading 'flat' is not phong, gouraud or gooch" render --heightmap ${HILLS} --shading flat)
expect_run(2 "--spacing 'pow2' is not equal" render --heightmap ${HILLS} --spacing pow2)
expect_run(2 "fov 180.000000 is outside (0, 180) degrees" render --heightmap ${HILLS} --fov 180)
expect_run(0 "wrote ${WORK}/down.png" render --heightmap ${HILLS} --eye 100,5000,100 --target 100,0,100 --size 64x48 --out ${WORK}/down.png)
expect_run(2 "eye and target are the same point" render --heightmap ${HILLS} --eye 1,2,3 --target 1,2,3)
expect_run(2 "--texel-size: '0' is not a positive finite number of metres" render --heightmap ${HEIGHTMAPS}/hills_257.png --texel-size 0)
expect_run(2 "tessera: error [Usage]: render: --heightmap or --scene is required" render)
expect_run(2 "tessera: error [Usage]: " render --size)
expect_run(0 "wrote ${WORK}/scene.png" render --scene ${HEIGHTMAPS}/hills_257.toml --out ${WORK}/scene.png)
expect_run(0 "wrote ${WORK}/far.png" render --heightmap ${HILLS} --world-offset 1e7,0,1e7 --reversed-z --size 64x48 --out ${WORK}/far.png)
expect_run(0 "--spacing" render --help)
expect_run(0 "--error-targets" bench --help)
expect_run(2 "--policies: 'fast' is not uniform" bench --heightmap ${HILLS} --policies fast)

# No GL 4 context: exit 3 and a message saying what was found.
set(ENV{MESA_GL_VERSION_OVERRIDE} 3.3)
expect_run(3 "tessera: error [ContextUnavailable]: no OpenGL 4.5 core context with tessellation" render --heightmap ${HILLS} --out ${WORK}/x.png)
unset(ENV{MESA_GL_VERSION_OVERRIDE})

file(REMOVE_RECURSE ${WORK})
