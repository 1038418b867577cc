# The report: `cmake --build --preset report` (or report-quick) runs this script (cmake -P) from the build
# tree. It runs the three benchmarks and the stability tests with OSGSHADERFX_REPORT_DIR set (each writes
# its tables there as .tsv, tests/support/ReportTable.h), then writes REPORT_DIR/report.md: the machine,
# Mesa and OSG, each effect's error against run time, the frame times against the peers, the stability
# catalogue; and one gnuplot PNG per effect. Nothing in it is typed by hand: every figure is this run's.
#
# -D: REPORT_DIR, QUICK (ON: the benchmarks' --quick), BENCH_ANISO, BENCH_MORPH, BENCH_GRASS,
#     RENDER_TESTS, RENDER_TOOL, LIBRARY_PATH (OSG_LIBRARY_PATH), SOURCE_DIR, GNUPLOT (may be empty).
cmake_minimum_required(VERSION 3.16)

set(data "${REPORT_DIR}/data")
file(REMOVE_RECURSE "${REPORT_DIR}")
file(MAKE_DIRECTORY "${data}")
set(ENV{OSGSHADERFX_REPORT_DIR} "${data}")
set(ENV{OSG_LIBRARY_PATH} "${LIBRARY_PATH}")
set(ENV{OSG_NOTIFY_LEVEL} "WARN")

set(quickArgs)
set(command "cmake --build --preset report")
set(mode "full: the benchmarks' own rounds and frame counts")
if(QUICK)
    set(quickArgs --quick)
    set(command "cmake --build --preset report-quick")
    set(mode "quick: the benchmarks' --quick, one round, fewer frames and sizes, noisier figures")
endif()

function(run_step name)
    message(STATUS "report: ${name}")
    string(TIMESTAMP started "%s")
    execute_process(COMMAND ${ARGN}
        OUTPUT_FILE "${data}/${name}.txt" ERROR_FILE "${data}/${name}.err"
        RESULT_VARIABLE result)
    string(TIMESTAMP ended "%s")
    math(EXPR seconds "${ended} - ${started}")
    if(NOT result EQUAL 0)
        file(READ "${data}/${name}.err" err)
        message(FATAL_ERROR "report: ${name} failed (${result}):\n${err}")
    endif()
    set(SECONDS_${name} ${seconds} PARENT_SCOPE)
endfunction()

run_step(benchmark_aniso "${BENCH_ANISO}" ${quickArgs})
run_step(benchmark_aniso_serial "${BENCH_ANISO}" --times --serial ${quickArgs})
run_step(benchmark_morph "${BENCH_MORPH}" ${quickArgs})
run_step(benchmark_grass "${BENCH_GRASS}" ${quickArgs})
run_step(stability "${RENDER_TESTS}" "*stays finite*")

# The machine, Mesa, OSG.
execute_process(COMMAND uname -srm OUTPUT_VARIABLE kernel OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
cmake_host_system_information(RESULT memory QUERY TOTAL_PHYSICAL_MEMORY)
set(cpu "unknown")
if(EXISTS /proc/cpuinfo)
    file(STRINGS /proc/cpuinfo cpuLines REGEX "^model name")
    list(GET cpuLines 0 cpuLine)
    string(REGEX REPLACE "^model name[ \t]*:[ \t]*" "" cpu "${cpuLine}")
endif()
execute_process(COMMAND "${RENDER_TOOL}" "${SOURCE_DIR}/examples/data/anisotropic.osgt" -o "${data}/probe.png"
    --size 16x16 OUTPUT_VARIABLE probe ERROR_VARIABLE probeErr OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^wrote [^ ]+ \\([0-9]+x[0-9]+, (.*)\\)$" "\\1" gl "${probe}")
set(osg "unknown")
find_program(OSGVERSION osgversion)
if(OSGVERSION)
    execute_process(COMMAND "${OSGVERSION}" OUTPUT_VARIABLE osg OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
string(TIMESTAMP now "%Y-%m-%d %H:%M UTC" UTC)

# A .tsv table as Markdown.
function(markdown_table tsv out)
    if(NOT EXISTS "${tsv}")
        set(${out} "(not produced by this run)\n" PARENT_SCOPE)
        return()
    endif()
    file(STRINGS "${tsv}" lines)
    set(md "")
    set(first TRUE)
    foreach(line IN LISTS lines)
        string(REPLACE "\t" " | " cells "${line}")
        string(APPEND md "| ${cells} |\n")
        if(first)
            string(REGEX MATCHALL "\t" tabs "${line}")
            set(separator "| --- |")
            foreach(tab IN LISTS tabs)
                string(APPEND separator " --- |")
            endforeach()
            string(APPEND md "${separator}\n")
            set(first FALSE)
        endif()
    endforeach()
    set(${out} "${md}" PARENT_SCOPE)
endfunction()

# One plot: `using` columns of the .tsv against each other, errors on a log scale, points labelled by
# the first column; the x axis on a log scale too with `xlogscale`.
function(plot name title xlabel ylabel xcol ycols xlogscale)
    if(NOT GNUPLOT OR NOT EXISTS "${data}/${name}.tsv")
        set(PLOT_${name} "" PARENT_SCOPE)
        return()
    endif()
    set(gp "set terminal pngcairo size 900,560 font ',10'\nset output '${REPORT_DIR}/${name}.png'\n")
    string(APPEND gp "set datafile separator '\\t'\nset key outside bottom center horizontal\nset grid\n")
    string(APPEND gp "set title \"${title}\"\nset xlabel \"${xlabel}\"\nset ylabel \"${ylabel}\"\n")
    string(APPEND gp "set logscale y\nset format y '%.0e'\n")
    if(xlogscale)
        string(APPEND gp "set logscale x\nset format x '%.0e'\n")
    endif()
    # The header row names the series (autotitle columnheader); the first column labels the points.
    string(APPEND gp "set key autotitle columnheader\n")
    set(plots "")
    set(styles 7 5 9 11)
    set(i 0)
    foreach(ycol IN LISTS ycols)
        list(GET styles ${i} pt)
        string(APPEND plots "'${data}/${name}.tsv' using ${xcol}:${ycol} with points pt ${pt} ps 1.3, ")
        math(EXPR i "${i} + 1")
    endforeach()
    list(GET ycols 0 firstY)
    string(APPEND plots "'${data}/${name}.tsv' using ${xcol}:${firstY}:1 with labels left offset 0.8,0.4 font ',7' notitle")
    string(APPEND gp "plot ${plots}\n")
    file(WRITE "${data}/${name}.gp" "${gp}")
    execute_process(COMMAND "${GNUPLOT}" "${data}/${name}.gp" RESULT_VARIABLE result ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "report: gnuplot failed on ${name}:\n${err}")
    endif()
    set(PLOT_${name} "![${title}](${name}.png)\n\n" PARENT_SCOPE)
endfunction()

plot(aniso-error "AnisotropicEffect: error against the double reference, against frame time" "ms/frame (512x512, 99856 triangles)"
    "error (colour units)" 4 "2;3" OFF)
plot(grass-error "GrassField: wind error of the sine methods against frame time (100k objects)" "ms/frame"
    "largest top error (fraction of the blade height)" 4 "2" OFF)
plot(morph-error "MorphGeometry: stored displacement error against the model's offset (no time trade-off)"
    "offset of the model (m)" "largest error of a 1e-3 displacement (m)" 1 "2;3" ON)

plot(grass-page-memory "GrassField paged at 50 blades per m2: resident memory against the area" "area (m2)"
    "MiB" 1 "2;5" ON)
plot(grass-page-frame-time "GrassField paged: frame time against the blades in the pages built" "blades built"
    "ms/frame (256x256)" 1 "2" ON)
plot(grass-lod "GrassField distance LOD (1M objects, 100k quick): image difference against frame time" "ms/frame (512x512)"
    "difference from the full field (/255)" 2 "5;7" OFF)

foreach(t aniso-error aniso-frame-time aniso-frame-time-serial grass-error grass-frame-time grass-yield grass-lod
        grass-page-memory grass-page-frame-time grass-page-fly morph-error morph-frame-time morph-half stability)
    markdown_table("${data}/${t}.tsv" MD_${t})
endforeach()

# The stability catalogue's summary: cases, and how many had a non-finite texel.
set(cases 0)
set(dirty 0)
if(EXISTS "${data}/stability.tsv")
    file(STRINGS "${data}/stability.tsv" rows)
    list(REMOVE_AT rows 0)
    foreach(row IN LISTS rows)
        math(EXPR cases "${cases} + 1")
        string(REGEX MATCH "[^\t]*$" nonFinite "${row}")
        if(NOT nonFinite STREQUAL "0")
            math(EXPR dirty "${dirty} + 1")
        endif()
    endforeach()
endif()

file(WRITE "${REPORT_DIR}/report.md" "# osgShaderFX report

Written ${now} by `${command}` (${mode}). Every figure below is from this run; the
tables are the benchmarks' own (`osgshaderfx_benchmark_aniso`, `_morph`, `_grass`) and the stability
tests' (`osgShaderFXRenderTests \"*stays finite*\"`), whose full output is in `data/`.

| | |
| --- | --- |
| machine | ${cpu}, ${cores} logical cores, ${memory} MiB, ${kernel} |
| GL | ${gl} |
| OSG | ${osg} |
| run time | aniso ${SECONDS_benchmark_aniso} s (serial ${SECONDS_benchmark_aniso_serial} s), morph ${SECONDS_benchmark_morph} s, grass ${SECONDS_benchmark_grass} s, stability ${SECONDS_stability} s |

Frame times are the CPU rasteriser's (llvmpipe): compare ratios within one table, never across machines.

## AnisotropicEffect

Error of each evaluation against a double-precision evaluation of the strand model on the same sphere
(colour units, 0..1), its frame time, and the ratio to a pass-through shader on the same mesh measured in
the same run; the HAIR, GGX and WARD rows against their own double references, written from the papers
(`tests/support/AnisotropicModelsReference.h`), all per fragment.

${PLOT_aniso-error}${MD_aniso-error}
Frame times against the pass-through floor and the peer, `osgFX::AnisotropicLighting` (which renders a flat
grey under Mesa: its time, not its look). Each ratio is given for the wall time and for the process's CPU
time (llvmpipe's threads included), which other processes on the cores disturb less, and is to the mean of
the floor renders just before and just after the row's. The second floor reads
the normal and hands one vector to a fragment stage that writes it: the least any per-vertex lighting does.
Floors 3 and 4 have the effect's own inputs and outputs and none of its maths: floor 3 reads vertex, normal
and texture coordinate and hands two vectors on, as the per-pixel paths do; floor 4 hands one vector on and
makes one table fetch, as the per-vertex path does for one light. A path's ratio less its interface floor's
is what its shading maths cost.

${MD_aniso-frame-time}
The same rows with llvmpipe serial (`--serial`, LP_NUM_THREADS=0): the rasteriser runs on the drawing
thread, so wall time is the whole cost of a frame, the wall and CPU ratios agree, and the figures move less
with the scheduling of llvmpipe's threads on the cores (each frame's CPU time is checked to stay within its
wall time).

${MD_aniso-frame-time-serial}
## MorphGeometry

The morph evaluates p0 + sum w_i d_i exactly in float: it has no approximation to trade for time. Its error
is that of storing a displacement in float at the model's offset, RELATIVE (the displacement itself) against
ABSOLUTE (the target's position):

${PLOT_morph-error}${MD_morph-error}
Frame times against what a user compares with, the same mesh as a plain `osg::Geometry` drawn by fixed
function, beside the peers (`osgAnimation`'s software morph, and its hardware morph with a `morphing.vert`
written for the benchmark, as neither OSG nor Debian ships one). The rows are drawn in turn in one context,
at most seven beside the plain mesh, all from the camera that frames the plain sphere; a row's ratio is the
median of its frames' ratios to the plain frames beside them. "llvmpipe's bound" is the same morph under a
program that does nothing but morph (no lighting): what llvmpipe's texel fetches alone cost. Packed in half
floats, 8 targets take 3 fetches a vertex where full floats take 6, so with many targets the half-float rows
are the fastest; their error against full floats is below.

${MD_morph-frame-time}
`TargetPrecision HALF_FLOAT` against `FULL_FLOAT`: the GPU's blended positions of the 100k-vertex sphere, 8
targets at weight 1/8 each, read back in RGBA32F (the frame-time table has the half-float rows):

${MD_morph-half}
## GrassField

The wind's sine methods: the largest distance of a blade's top from the exact wind (in double, measured on
the GPU), the method's own bound, and frame time, with the ratio to the same quads as static geometry:

${PLOT_grass-error}${MD_grass-error}
Frame times against static geometry and the thesis's design (one Geode per object), from 30 degrees above:

${MD_grass-frame-time}
What yielding costs: the field with 0, 1, 4 and 16 spheres among its blades (the vertex stage's work does not
depend on whether they move), drawn in turn with the same quads as static geometry:

${MD_grass-yield}
Distance LOD (`LodDistance`): the example's view of the field with fewer, wider blades far off, drawn in turn
with the full field and its static floor; the frame's difference from the full field's, per pixel and of
8x8-pixel block means (/255):

${PLOT_grass-lod}${MD_grass-lod}
A paged field (README, *Grass over a terrain*) at 50 blades per m²: the resident memory a fresh process adds
for the field against its area (the pages held are those the budget holds; those built, the ones in view),
then frame time against the blades built, then flying at 50 m/s against a still eye (no frame waits for a
page; the pager's threads share the cores with llvmpipe's):

${PLOT_grass-page-memory}${MD_grass-page-memory}
${PLOT_grass-page-frame-time}${MD_grass-page-frame-time}
${MD_grass-page-fly}
## Stability catalogue

Stiff and extreme inputs rendered to RGBA32F, every texel checked: ${cases} cases, ${dirty} with a
non-finite texel. Largest value: the largest finite channel value; bound: what the lighting can reach.

${MD_stability}")
message(STATUS "report: ${REPORT_DIR}/report.md")
