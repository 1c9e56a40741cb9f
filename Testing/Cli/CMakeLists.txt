# The slim tool from the command line.
add_test(NAME SLIM::Cli-Help COMMAND "$<TARGET_FILE:slim>" --help)
set_tests_properties(SLIM::Cli-Help PROPERTIES
  LABELS "cli"
  PASS_REGULAR_EXPRESSION "info")

add_test(NAME SLIM::Cli-BadSubcommand COMMAND "$<TARGET_FILE:slim>" frobnicate)
set_tests_properties(SLIM::Cli-BadSubcommand PROPERTIES LABELS "cli" WILL_FAIL TRUE)

# Bad arguments, refused before anything is read or rendered: one line "slim: MESSAGE" and
# exit status 1 (exit_status.py prints the status after the command's output); --help exits 0.
function (_slim_exit_status_test name regex)
  add_test(NAME SLIM::Cli-${name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/exit_status.py"
      "$<TARGET_FILE:slim>" ${ARGN})
  set_tests_properties(SLIM::Cli-${name} PROPERTIES LABELS "cli"
    ENVIRONMENT "SLIM_GL_BACKEND=egl;DISPLAY=" PASS_REGULAR_EXPRESSION "${regex}")
endfunction ()
function (_slim_bad_argument_test name message)
  _slim_exit_status_test(${name} "^slim: ${message}\nexit status: 1\n$" ${ARGN})
endfunction ()
_slim_exit_status_test(HelpStatus "Subcommands:.*\nexit status: 0\n$" --help)
_slim_exit_status_test(FitHelpStatus "--tolerance.*\nexit status: 0\n$" fit --help)
_slim_bad_argument_test(FitNoOutput "--output is required" fit points.xyz)
set(tolerance_wants "--tolerance: must be a finite number in \\(0, 1\\], got")
foreach (value IN ITEMS nan inf -inf -1 0 2 1e400 abc)
  _slim_bad_argument_test(FitTolerance_${value} "${tolerance_wants} ${value}"
    fit points.xyz -o never.vtp --tolerance ${value})
  _slim_bad_argument_test(RenderTolerance_${value} "${tolerance_wants} ${value}"
    render points.xyz -o never.png --tolerance ${value})
endforeach ()
_slim_bad_argument_test(FitMaxDepthFraction "--max-depth: must be an integer in \\[0, 20\\], got 1.5"
  fit points.xyz -o never.vtp --max-depth 1.5)
_slim_bad_argument_test(FitThreadsNegative "--threads: must be an integer in \\[0, 1024\\], got -1"
  fit points.xyz -o never.vtp --threads -1)
_slim_bad_argument_test(FitSupportFactorNaN "--support-factor: must be a finite number in \\[0.5, 4\\], got nan"
  fit points.xyz -o never.vtp --support-factor nan)
_slim_bad_argument_test(FitFaceSpacingTooLarge "--face-spacing: must be a finite number in \\[0, 1\\], got 2"
  fit points.xyz -o never.vtp --face-spacing 2)
_slim_bad_argument_test(RenderBlendFactorInf "--blend-factor: must be a finite number in \\[1, 4\\], got inf"
  render tree.vtp -o never.png --blend-factor inf)
_slim_bad_argument_test(RenderColorNaN "--color: must be a finite number in \\[0, 1\\], got nan"
  render tree.vtp -o never.png --color 1 nan 0)
_slim_bad_argument_test(RenderErrorThresholdNegative "--error-threshold: must be a finite number >= 0, got -1e-3"
  render tree.vtp -o never.png --error-threshold -1e-3)
_slim_bad_argument_test(RenderPixelThresholdHuge "--pixel-threshold: must be a finite number in \\[0, 1000000\\], got 1e9"
  render tree.vtp -o never.png --pixel-threshold 1e9)
_slim_bad_argument_test(BenchMaxSecondsInf "--max-seconds: must be a finite number > 0, got inf"
  bench render generated --max-seconds inf)
_slim_bad_argument_test(BenchMaxSecondsNegative "--max-seconds: must be a finite number > 0, got -2"
  bench render generated --max-seconds -2)
_slim_bad_argument_test(BenchToleranceNaN "${tolerance_wants} nan"
  bench render generated --tolerance nan)
_slim_bad_argument_test(BenchFramesZero "--frames: must be an integer in \\[1, 100000\\], got 0"
  bench render generated --frames 0)
_slim_bad_argument_test(BenchThresholdsNaN "--thresholds: must be a finite number > 0, got nan"
  bench lod generated --thresholds 2,nan)
_slim_bad_argument_test(BenchSizeZero "--size: must be WxH with W and H > 0 \\(e.g. 512x512\\), got 0x5"
  bench render generated --size 0x5)
# Image sizes: malformed ones are refused as arguments; ones the OpenGL context cannot render
# (its largest viewport, texture or renderbuffer; or more memory than the machine has left)
# are refused before rendering, naming the limit; a small one still renders.
foreach (size IN ITEMS 0x5 -3x4 abcxdef)
  _slim_bad_argument_test(RenderSize_${size} "--size: must be WxH with W and H > 0 \\(e.g. 512x512\\), got ${size}"
    render "${CMAKE_SOURCE_DIR}/Data/torus.vtp" -o never.png --size ${size})
endforeach ()
set(too_large "larger than this OpenGL context's largest (viewport|texture|renderbuffer) \\([0-9]+x[0-9]+\\)")
_slim_bad_argument_test(RenderSize_20000x20000
  "--size 20000x20000: (${too_large}|needs about [0-9.]+ GiB for its render targets, more than the [0-9.]+ GiB of memory available)"
  render "${CMAKE_SOURCE_DIR}/Data/torus.vtp" -o never.png --size 20000x20000)
_slim_bad_argument_test(RenderSize_100000x1 "--size 100000x1: ${too_large}"
  render "${CMAKE_SOURCE_DIR}/Data/torus.vtp" -o never.png --size 100000x1)
_slim_exit_status_test(RenderSize_64x48 "^wrote [^\n]*64x48, vtkSLIMMapper, 780 nodes[^\n]*\nexit status: 0\n$"
  render "${CMAKE_SOURCE_DIR}/Data/torus.vtp" -o "${CMAKE_CURRENT_BINARY_DIR}/torus-64x48.png" --size 64x48)
set_tests_properties(SLIM::Cli-RenderSize_20000x20000 SLIM::Cli-RenderSize_100000x1
  SLIM::Cli-RenderSize_64x48 PROPERTIES LABELS "cli;egl")

foreach (backend IN LISTS SLIM_TEST_BACKENDS)
  set(cmd "$<TARGET_FILE:slim>" info --gl --backend "${backend}")
  if (backend STREQUAL "x11")
    list(PREPEND cmd "${SLIM_X11_TEST_WRAPPER}")
  endif ()
  _slim_backend_environment("${backend}" env)
  add_test(NAME "SLIM::Cli-InfoGL-${backend}" COMMAND ${cmd})
  set_tests_properties("SLIM::Cli-InfoGL-${backend}" PROPERTIES
    LABELS "cli;${backend}"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "2 draw buffers: yes"
    FAIL_REGULAR_EXPRESSION "available: +no")
endforeach ()

# slim info FILE / slim convert IN OUT (SLIM::IO). Bad input: non-zero exit, one line.
add_test(NAME SLIM::Cli-InfoMissingFile
  COMMAND "$<TARGET_FILE:slim>" info "${CMAKE_CURRENT_BINARY_DIR}/no-such-tree.slim2t")
add_test(NAME SLIM::Cli-InfoNotATree
  COMMAND "$<TARGET_FILE:slim>" info --format slim2t "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
add_test(NAME SLIM::Cli-ConvertMissingInput
  COMMAND "$<TARGET_FILE:slim>" convert "${CMAKE_CURRENT_BINARY_DIR}/no-such-tree.slim2"
    "${CMAKE_CURRENT_BINARY_DIR}/never-written.vtp")
set_tests_properties(SLIM::Cli-InfoMissingFile SLIM::Cli-InfoNotATree
  SLIM::Cli-ConvertMissingInput PROPERTIES LABELS "cli" WILL_FAIL TRUE)
add_test(NAME SLIM::Cli-InfoNotATreeReason
  COMMAND "$<TARGET_FILE:slim>" info --format slim2t "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
set_tests_properties(SLIM::Cli-InfoNotATreeReason PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "slim: [^\n]*CMakeLists.txt: [^\n]*not a \\.slim2t file")

set(slim_moai "${SLIM_SHARED_DIR}/data/slim/moai_0.02.slim2")
set(slim_pai "${SLIM_SHARED_DIR}/data/slim/pai.slim2t")
if (EXISTS "${slim_moai}" AND EXISTS "${slim_pai}")
  set(out "${CMAKE_CURRENT_BINARY_DIR}/convert")
  file(MAKE_DIRECTORY "${out}")
  add_test(NAME SLIM::Cli-InfoMoai COMMAND "$<TARGET_FILE:slim>" info "${slim_moai}")
  set_tests_properties(SLIM::Cli-InfoMoai PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "format: +slim2 \\(degree 2\\)\nnodes: +6948\nleaves: +5421\nroots: +410\nlevels: +5 ")
  # Seeded damage to both files (truncation, overwritten bytes and counts, NaN floats...):
  # every one is read or refused with a message, none crashes or hangs.
  add_test(NAME SLIM::Cli-InfoDamagedFiles
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs.py"
      "$<TARGET_FILE:slim>" info "${CMAKE_CURRENT_BINARY_DIR}/damaged-trees" 20261214 600
      "${slim_moai}" "${slim_pai}")
  set_tests_properties(SLIM::Cli-InfoDamagedFiles PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "600 damaged files, 0 failures")
  add_test(NAME SLIM::Cli-InfoPai COMMAND "$<TARGET_FILE:slim>" info "${slim_pai}")
  set_tests_properties(SLIM::Cli-InfoPai PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "nodes: +49367\nleaves: +24684\nroots: +1\nlevels: +19 \\(max depth 18\\)")
  # moai .slim2 -> .vtp -> info; pai .slim2t -> .vtp -> .slim2t, byte-identical to the input.
  add_test(NAME SLIM::Cli-ConvertMoaiToVtp
    COMMAND "$<TARGET_FILE:slim>" convert "${slim_moai}" "${out}/moai.vtp")
  add_test(NAME SLIM::Cli-InfoMoaiVtp COMMAND "$<TARGET_FILE:slim>" info "${out}/moai.vtp")
  add_test(NAME SLIM::Cli-ConvertPaiToVtp
    COMMAND "$<TARGET_FILE:slim>" convert "${slim_pai}" "${out}/pai.vtp")
  add_test(NAME SLIM::Cli-ConvertPaiBack
    COMMAND "$<TARGET_FILE:slim>" convert "${out}/pai.vtp" "${out}/pai.slim2t")
  add_test(NAME SLIM::Cli-ConvertPaiIdentical
    COMMAND "${CMAKE_COMMAND}" -E compare_files "${slim_pai}" "${out}/pai.slim2t")
  set_tests_properties(SLIM::Cli-ConvertMoaiToVtp PROPERTIES LABELS "cli"
    FIXTURES_SETUP slim_moai_vtp PASS_REGULAR_EXPRESSION "6948 nodes, 5421 leaves")
  set_tests_properties(SLIM::Cli-InfoMoaiVtp PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED slim_moai_vtp
    PASS_REGULAR_EXPRESSION "format: +vtp\nnodes: +6948\nleaves: +5421\n")
  set_tests_properties(SLIM::Cli-ConvertPaiToVtp PROPERTIES LABELS "cli"
    FIXTURES_SETUP slim_pai_vtp PASS_REGULAR_EXPRESSION "49367 nodes, 24684 leaves")
  set_tests_properties(SLIM::Cli-ConvertPaiBack PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED slim_pai_vtp FIXTURES_SETUP slim_pai_back)
  set_tests_properties(SLIM::Cli-ConvertPaiIdentical PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED slim_pai_back)
endif ()

# slim fit (vtkSLIMFitter). Bad input: non-zero exit and a one-line reason.
set(fit_out "${CMAKE_CURRENT_BINARY_DIR}/fit")
file(MAKE_DIRECTORY "${fit_out}")
add_test(NAME SLIM::Cli-FitMissingInput
  COMMAND "$<TARGET_FILE:slim>" fit "${fit_out}/no-such-points.xyz" -o "${fit_out}/never.vtp")
add_test(NAME SLIM::Cli-FitNotPoints
  COMMAND "$<TARGET_FILE:slim>" fit "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt" -o "${fit_out}/never.vtp")
add_test(NAME SLIM::Cli-FitBadDegree
  COMMAND "$<TARGET_FILE:slim>" fit "${fit_out}/no-such-points.xyz" -o "${fit_out}/never.vtp"
    --degree cubic)
set_tests_properties(SLIM::Cli-FitMissingInput SLIM::Cli-FitNotPoints SLIM::Cli-FitBadDegree
  PROPERTIES LABELS "cli" WILL_FAIL TRUE)
add_test(NAME SLIM::Cli-FitMissingInputReason
  COMMAND "$<TARGET_FILE:slim>" fit "${fit_out}/no-such-points.xyz" -o "${fit_out}/never.vtp")
set_tests_properties(SLIM::Cli-FitMissingInputReason PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "^slim: [^\n]*no-such-points.xyz: no such file\n$")
add_test(NAME SLIM::Cli-FitNotPointsReason
  COMMAND "$<TARGET_FILE:slim>" fit "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt" -o "${fit_out}/never.vtp")
set_tests_properties(SLIM::Cli-FitNotPointsReason PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "^slim: [^\n]*CMakeLists.txt: unknown point file type '.txt'[^\n]*\n$")

# Seeded damage to small point clouds and meshes of each format slim fit reads: every
# one is fitted or refused with a message, none crashes or hangs.
set(slim_damage_inputs "")
foreach (model IN ITEMS bunny_res4.ply oni_pts.xyz block.off spot.obj)
  if (EXISTS "${SLIM_SHARED_DIR}/data/models/${model}")
    list(APPEND slim_damage_inputs "${SLIM_SHARED_DIR}/data/models/${model}")
  endif ()
endforeach ()
if (slim_damage_inputs)
  add_test(NAME SLIM::Cli-FitDamagedFiles
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs.py"
      "$<TARGET_FILE:slim>" fit "${CMAKE_CURRENT_BINARY_DIR}/damaged-points" 20261214 400
      ${slim_damage_inputs})
  set_tests_properties(SLIM::Cli-FitDamagedFiles PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "400 damaged files, 0 failures")
endif ()

set(slim_bunny_pts "${SLIM_SHARED_DIR}/data/models/bunny_pts.xyz")
if (EXISTS "${slim_bunny_pts}")
  # The same fit with 1 and 2 threads: byte-identical files; the tree reads back oriented.
  foreach (threads IN ITEMS 1 2)
    add_test(NAME SLIM::Cli-FitBunnyThreads${threads}
      COMMAND "$<TARGET_FILE:slim>" fit "${slim_bunny_pts}" -o "${fit_out}/bunny-${threads}.vtp"
        --tolerance 2e-3 --threads ${threads})
    set_tests_properties(SLIM::Cli-FitBunnyThreads${threads} PROPERTIES LABELS "cli"
      FIXTURES_SETUP slim_fit_bunny${threads}
      PASS_REGULAR_EXPRESSION "input: +[^\n]*bunny_pts.xyz \\(34835 points, normals: [^\n]*\\)\nnodes: +[0-9]+\nleaves: +[0-9]+ \\([0-9]+ linear, [0-9]+ sharp\\)\ndepth: +[0-9]+\ntolerance: +0.002 [^\n]*\nRMS error: +[0-9.e-]+ x diagonal[^\n]*\nmax error: [^\n]*\nseconds: [^\n]*, ${threads} threads\\)\nwritten: ")
  endforeach ()
  add_test(NAME SLIM::Cli-FitBunnyIdentical
    COMMAND "${CMAKE_COMMAND}" -E compare_files "${fit_out}/bunny-1.vtp" "${fit_out}/bunny-2.vtp")
  add_test(NAME SLIM::Cli-FitBunnyInfo COMMAND "$<TARGET_FILE:slim>" info "${fit_out}/bunny-1.vtp")
  add_test(NAME SLIM::Cli-FitTreeIsNotPoints
    COMMAND "$<TARGET_FILE:slim>" fit "${fit_out}/bunny-1.vtp" -o "${fit_out}/never.vtp")
  set_tests_properties(SLIM::Cli-FitBunnyIdentical PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED "slim_fit_bunny1;slim_fit_bunny2")
  set_tests_properties(SLIM::Cli-FitBunnyInfo PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED slim_fit_bunny1 PASS_REGULAR_EXPRESSION "roots: +1\n[^\n]*\n[^\n]*\n[^\n]*\noriented: +yes")
  set_tests_properties(SLIM::Cli-FitTreeIsNotPoints PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED slim_fit_bunny1
    PASS_REGULAR_EXPRESSION "^slim: [^\n]*bunny-1.vtp: the points have no 'Normals' array\n$")
endif ()

set(slim_block_off "${SLIM_SHARED_DIR}/data/models/block.off")
if (EXISTS "${slim_block_off}")
  # A mesh's faces are sampled (vtkSLIMFitter::SampleFaces): reported, the same tree with 1
  # and 2 threads; --no-face-samples fits the 2,132 vertices alone.
  foreach (threads IN ITEMS 1 2)
    add_test(NAME SLIM::Cli-FitBlockFaces${threads}
      COMMAND "$<TARGET_FILE:slim>" fit "${slim_block_off}" -o "${fit_out}/block-${threads}.vtp"
        -q --threads ${threads})
    set_tests_properties(SLIM::Cli-FitBlockFaces${threads} PROPERTIES LABELS "cli"
      FIXTURES_SETUP slim_fit_block${threads}
      PASS_REGULAR_EXPRESSION "\\(2132 points, [^\n]*\nfaces: +[0-9]+ points sampled on 4272 faces, spacing 0.01581 x diagonal[^\n]*\nmin points: +8 \\(a coarse mesh")
  endforeach ()
  # A coarse mesh's balls hold 8 points (vtkSLIMFitter::FaceSampledMinimumPoints): with
  # --face-min-points 15 the fit is the one of MinimumPoints 15 before it (4,941 nodes
  # against the default's 5,381), and no line says otherwise.
  add_test(NAME SLIM::Cli-FitBlockFaceMinPoints
    COMMAND "$<TARGET_FILE:slim>" fit "${slim_block_off}" -o "${fit_out}/block-15.vtp"
      -q --face-min-points 15)
  set_tests_properties(SLIM::Cli-FitBlockFaceMinPoints PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "crease faces with their face normal\\)\nnodes: +4941\n"
    FAIL_REGULAR_EXPRESSION "min points:")
  add_test(NAME SLIM::Cli-FitBlockFacesIdentical
    COMMAND "${CMAKE_COMMAND}" -E compare_files "${fit_out}/block-1.vtp" "${fit_out}/block-2.vtp")
  set_tests_properties(SLIM::Cli-FitBlockFacesIdentical PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED "slim_fit_block1;slim_fit_block2")
  add_test(NAME SLIM::Cli-FitBlockVerticesOnly
    COMMAND "$<TARGET_FILE:slim>" fit "${slim_block_off}" -o "${fit_out}/block-vertices.vtp"
      -q --no-face-samples)
  set_tests_properties(SLIM::Cli-FitBlockVerticesOnly PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "\\(2132 points, [^\n]*\\)\nnodes: " FAIL_REGULAR_EXPRESSION "faces:")
endif ()

# Data/: `slim fit Data/torus.xyz --no-sharp` writes Data/torus.vtp byte for byte (the
# smooth torus is fitted without sharp nodes, Data/README.md), and the README's first run
# renders that tree headless.
set(data_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-data")
file(MAKE_DIRECTORY "${data_out}")
add_test(NAME SLIM::Cli-FitData
  COMMAND "$<TARGET_FILE:slim>" fit "${CMAKE_SOURCE_DIR}/Data/torus.xyz"
    -o "${data_out}/torus.vtp" -q --no-sharp)
add_test(NAME SLIM::Cli-FitDataIdentical
  COMMAND "${CMAKE_COMMAND}" -E compare_files "${CMAKE_SOURCE_DIR}/Data/torus.vtp"
    "${data_out}/torus.vtp")
set_tests_properties(SLIM::Cli-FitData PROPERTIES LABELS "cli" FIXTURES_SETUP slim_fit_data
  PASS_REGULAR_EXPRESSION "nodes: +780\nleaves: +560 ")
set_tests_properties(SLIM::Cli-FitDataIdentical PROPERTIES LABELS "cli"
  FIXTURES_REQUIRED slim_fit_data)
add_test(NAME SLIM::Cli-FirstRun
  COMMAND "$<TARGET_FILE:slim>" render "${CMAKE_SOURCE_DIR}/Data/torus.vtp"
    -o "${data_out}/torus.png" --camera 0,50,1 --stats)
set_tests_properties(SLIM::Cli-FirstRun PROPERTIES
  LABELS "cli;egl"
  ENVIRONMENT "SLIM_GL_BACKEND=egl;DISPLAY="
  PASS_REGULAR_EXPRESSION
    "wrote [^\n]*512x512, vtkSLIMMapper, 780 nodes, 560 leaves[^\n]*\nnodes drawn: 560")

# slim render: a generated torus (fitted by the Python example), every backend, GPU and
# CPU reference, buffers; bad input fails with a reason.
set(render_out "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-render")
file(MAKE_DIRECTORY "${render_out}")
add_test(NAME SLIM::Cli-RenderFitTorus
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/fit_model.py"
          -o "${render_out}/torus.vtp")
set_tests_properties(SLIM::Cli-RenderFitTorus PROPERTIES
  LABELS "cli;python"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION}"
  FIXTURES_SETUP slim_render_torus)
foreach (backend IN LISTS SLIM_TEST_BACKENDS)
  set(cmd "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/torus-${backend}.png"
    --size 200x150 --camera 0,50,1 --stats --buffers "${render_out}/torus-${backend}.vti")
  if (backend STREQUAL "x11")
    list(PREPEND cmd "${SLIM_X11_TEST_WRAPPER}")
  endif ()
  _slim_backend_environment("${backend}" env)
  add_test(NAME "SLIM::Cli-Render-${backend}" COMMAND ${cmd})
  set_tests_properties("SLIM::Cli-Render-${backend}" PROPERTIES
    LABELS "cli;rendering;${backend}"
    ENVIRONMENT "${env}"
    FIXTURES_REQUIRED slim_render_torus
    PASS_REGULAR_EXPRESSION "wrote [^\n]*200x150, vtkSLIMMapper, [0-9]+ nodes[^\n]*\nnodes drawn: [1-9]")
endforeach ()
add_test(NAME SLIM::Cli-RenderReference
  COMMAND "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/torus-cpu.png"
          --size 120x90 --reference --buffers "${render_out}/torus-cpu.vti")
set_tests_properties(SLIM::Cli-RenderReference PROPERTIES
  LABELS "cli"
  FIXTURES_REQUIRED slim_render_torus
  PASS_REGULAR_EXPRESSION "wrote [^\n]*120x90, CPU reference")
# slim render of the generated torus on the egl backend, its output matched by REGEX.
function (_slim_egl_render_test name png regex)
  add_test(NAME SLIM::Cli-${name}
    COMMAND "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/${png}"
            ${ARGN})
  set_tests_properties(SLIM::Cli-${name} PROPERTIES
    LABELS "cli;egl"
    ENVIRONMENT "SLIM_GL_BACKEND=egl;DISPLAY="
    FIXTURES_REQUIRED slim_render_torus
    PASS_REGULAR_EXPRESSION "${regex}")
endfunction ()
_slim_egl_render_test(RenderLOD torus-lod.png "cut: lod, [0-9]+ culled[^\n]*threshold 8"
  --size 100x100 --cut lod --pixel-threshold 8 --stats)
_slim_egl_render_test(RenderLODError torus-lod-error.png "cut: lod-error, [0-9]+ culled[^\n]*threshold 8"
  --size 100x100 --cut lod-error --pixel-threshold 8 --error-pixel-threshold 0.2 --stats)
_slim_egl_render_test(RenderFunctionBlend torus-f.png "wrote [^\n]*100x100, vtkSLIMMapper"
  --size 100x100 --blend functions --buffers "${render_out}/torus-f.vti")
_slim_egl_render_test(RenderRefinedBlend torus-r.png "wrote [^\n]*100x100, vtkSLIMMapper"
  --size 100x100 --blend refined --buffers "${render_out}/torus-r.vti")
_slim_egl_render_test(RenderRefinedTwice torus-r2.png "wrote [^\n]*100x100, vtkSLIMMapper"
  --size 100x100 --blend refined --refine-iterations 2)
add_test(NAME SLIM::Cli-RenderRefineWithoutRefined
  COMMAND "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/x.png"
    --refine-iterations 2)
set_tests_properties(SLIM::Cli-RenderRefineWithoutRefined PROPERTIES
  LABELS "cli" FIXTURES_REQUIRED slim_render_torus
  PASS_REGULAR_EXPRESSION "--refine-iterations applies to --blend refined")
# The blend of hits' gate (issue 14; docs/accuracy.md) and its misuse.
_slim_egl_render_test(RenderHitsGate torus-gate.png "wrote [^\n]*100x100, vtkSLIMMapper"
  --size 100x100 --hits-gate 0.5)
add_test(NAME SLIM::Cli-RenderHitsGateWithFunctions
  COMMAND "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/x.png"
    --blend functions --hits-gate 0.5)
set_tests_properties(SLIM::Cli-RenderHitsGateWithFunctions PROPERTIES
  LABELS "cli" FIXTURES_REQUIRED slim_render_torus
  PASS_REGULAR_EXPRESSION "--hits-gate applies to --blend hits")
_slim_egl_render_test(RenderColorBy torus-level.png "wrote [^\n]*100x100, vtkSLIMMapper"
  --size 100x100 --color-by Level)
add_test(NAME SLIM::Cli-RenderColorByMissing
  COMMAND "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/x.png" --color-by Nope)
set_tests_properties(SLIM::Cli-RenderColorByMissing PROPERTIES
  LABELS "cli" FIXTURES_REQUIRED slim_render_torus
  PASS_REGULAR_EXPRESSION "no point array 'Nope' [(]it has: Radius")
add_test(NAME SLIM::Cli-RenderBadBlend
  COMMAND "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/x.png" --blend mean)
set_tests_properties(SLIM::Cli-RenderBadBlend PROPERTIES
  LABELS "cli" FIXTURES_REQUIRED slim_render_torus PASS_REGULAR_EXPRESSION "--blend: mean not in")
add_test(NAME SLIM::Cli-RenderMissingFile
  COMMAND "$<TARGET_FILE:slim>" render "${render_out}/no-such-file.slim2t" -o "${render_out}/x.png")
set_tests_properties(SLIM::Cli-RenderMissingFile PROPERTIES
  LABELS "cli" PASS_REGULAR_EXPRESSION "^slim: [^\n]*no-such-file")
add_test(NAME SLIM::Cli-RenderBadSize
  COMMAND "$<TARGET_FILE:slim>" render "${render_out}/torus.vtp" -o "${render_out}/x.png" --size 12)
set_tests_properties(SLIM::Cli-RenderBadSize PROPERTIES
  LABELS "cli" FIXTURES_REQUIRED slim_render_torus PASS_REGULAR_EXPRESSION "^slim: --size: must be WxH with W and H > 0 \\(e.g. 512x512\\), got 12\n$")

# slim bench on the generated torus only (no shared data): a few frames at a small size.
if ("egl" IN_LIST SLIM_TEST_BACKENDS)
  set(bench_out "${CMAKE_CURRENT_BINARY_DIR}/bench")
  _slim_backend_environment(egl env)
  add_test(NAME SLIM::Cli-BenchTable-egl
    COMMAND "$<TARGET_FILE:slim>" bench table generated --size 96x96 --frames 3 --warmup 1
      --generated-points 8000 --csv "${bench_out}")
  set_tests_properties(SLIM::Cli-BenchTable-egl PROPERTIES
    LABELS "cli;egl"
    ENVIRONMENT "${env}"
    FIXTURES_SETUP slim_bench_csv
    PASS_REGULAR_EXPRESSION "GL renderer: [^\n]+\n.*\\| model +\\| total nodes +\\| leaf nodes +\\| CPU fps +\\| mapper fps \\(leaves\\) +\\| mapper fps \\(LOD\\) +\\| LOD nodes +\\|[^\n]*\n\\|:-+\\|[^\n]*\n\\| generated +\\| +[0-9,]+ \\| +[0-9,]+ \\| +[0-9.]+ \\| +[0-9.]+ \\| +[0-9.]+ \\| +[0-9,]+ \\|"
    FAIL_REGULAR_EXPRESSION "ERROR: ")
  add_test(NAME SLIM::Cli-BenchCsv COMMAND "${CMAKE_COMMAND}" -E cat "${bench_out}/table1.csv")
  set_tests_properties(SLIM::Cli-BenchCsv PROPERTIES
    LABELS "cli"
    FIXTURES_REQUIRED slim_bench_csv
    PASS_REGULAR_EXPRESSION "^model,total_nodes,leaf_nodes,cpu_fps,mapper_fps_leaves,mapper_fps_lod,lod_nodes,[^\n]*\ngenerated,[0-9]+,[0-9]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9]+,")
  # The surface against the source mesh per blend (no mesh for the generated torus: the
  # distances are '-'; TestSLIMMapperSurfaceQuality.py checks them on shared meshes).
  add_test(NAME SLIM::Cli-BenchSurface-egl
    COMMAND "$<TARGET_FILE:slim>" bench surface generated --size 96x96 --frames 3 --warmup 1
      --generated-points 8000)
  set_tests_properties(SLIM::Cli-BenchSurface-egl PROPERTIES
    LABELS "cli;egl"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "\\| model +\\| blend +\\| fps best +\\|[^\n]*\n\\|:-+\\|[^\n]*\n\\| generated +\\| +hits \\| +[0-9.]+ \\| +[0-9.]+ \\| +[0-9,]+ \\| +[0-9,]+ \\| +- \\|.*\\| generated +\\| +refined x4 \\|"
    FAIL_REGULAR_EXPRESSION "ERROR: ")
  # The LOD sweep with the error-guarded cut: one row per zoom and threshold, the worst
  # case per threshold, and its CSV.
  add_test(NAME SLIM::Cli-BenchLodSweep-egl
    COMMAND "$<TARGET_FILE:slim>" bench lod generated --size 96x96 --frames 3 --warmup 1
      --generated-points 8000 --thresholds 2,8 --zooms 0.5,1 --lod-cut error
      --csv "${bench_out}/sweep")
  set_tests_properties(SLIM::Cli-BenchLodSweep-egl PROPERTIES
    LABELS "cli;egl"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "SCREEN_ERROR at PixelThreshold 2 px, ErrorPixelThreshold 0.1 px[^\n]*\n.*\| generated +\| +0.50 \| +2.00 \|[^\n]*\n\| generated +\| +0.50 \| +8.00 \|[^\n]*\n\| generated +\| +1.00 \| +2.00 \|[^\n]*\n\| generated +\| +1.00 \| +8.00 \|.*  8.00 px: most pixels differing [0-9.]+%, speed-up [0-9.]+x to [0-9.]+x.*wrote [^\n]*lod_sweep.csv"
    FAIL_REGULAR_EXPRESSION "ERROR: ")
  # The supersampled reference: at 2 px the cut draws about the leaves, so both images are
  # as close to the reference (single-digit percentages: its silhouettes are antialiased);
  # a broken downsampling would put them far from it.
  add_test(NAME SLIM::Cli-BenchLodReference-egl
    COMMAND "$<TARGET_FILE:slim>" bench lod generated --size 96x96 --frames 3 --warmup 1
      --generated-points 8000 --thresholds 2 --zooms 1 --reference 2
      --csv "${bench_out}/reference")
  set_tests_properties(SLIM::Cli-BenchLodReference-egl PROPERTIES
    LABELS "cli;egl"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "\\| leaves vs 2x2 reference \\| LOD vs 2x2 reference \\|[^\n]*\n[^\n]*\n\\| generated +\\| +1.00 \\| +2.00 \\|[^\n]*\\| +[0-9]\\.[0-9]+% \\| +[0-9]\\.[0-9]+% \\|\n.*2.00 px: most pixels differing [0-9.]+%, speed-up [0-9.]+x to [0-9.]+x; LOD farther from the reference than the leaves by at most -?0\\.[0-9]+ points.*wrote [^\n]*lod_sweep.csv"
    FAIL_REGULAR_EXPRESSION "ERROR: ")
  add_test(NAME SLIM::Cli-BenchLodReferenceBad
    COMMAND "$<TARGET_FILE:slim>" bench lod generated --thresholds 2 --reference 1)
  set_tests_properties(SLIM::Cli-BenchLodReferenceBad PROPERTIES
    LABELS "cli"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "^slim: --reference must be 0 \\(none\\) or 2 or more")
  # The supersampled reference belongs to `bench lod` alone: `bench table` refuses it.
  add_test(NAME SLIM::Cli-BenchLodReferenceAlone
    COMMAND "$<TARGET_FILE:slim>" bench table generated --reference 2)
  set_tests_properties(SLIM::Cli-BenchLodReferenceAlone PROPERTIES
    LABELS "cli"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "^slim: The following argument was not expected: --reference\n$")
  # The spellings before the subcommands fail, naming the new one.
  add_test(NAME SLIM::Cli-BenchRemovedSpelling
    COMMAND "$<TARGET_FILE:slim>" bench --render generated)
  set_tests_properties(SLIM::Cli-BenchRemovedSpelling PROPERTIES
    LABELS "cli"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "^slim: --render: is now `slim bench render`\n$")
  add_test(NAME SLIM::Cli-BenchLodSweepBad
    COMMAND "$<TARGET_FILE:slim>" bench lod generated --thresholds 2,0.01)
  set_tests_properties(SLIM::Cli-BenchLodSweepBad PROPERTIES
    LABELS "cli"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "^slim: --thresholds must lie in")
  add_test(NAME SLIM::Cli-BenchRender-egl
    COMMAND "$<TARGET_FILE:slim>" bench render generated --size 96x96 --frames 3 --warmup 1
      --generated-points 8000)
  set_tests_properties(SLIM::Cli-BenchRender-egl PROPERTIES
    LABELS "cli;egl"
    ENVIRONMENT "${env}"
    PASS_REGULAR_EXPRESSION "\\| model +\\| nodes +\\| drawn +\\| mapper fps best +\\|[^\n]*\\| CPU fps +\\| mapper/CPU +\\|[^\n]*\n[^\n]*\n\\| generated +\\|.*\\| model +\\| pass +\\| cut nodes +\\| billboards +\\| fragments +\\| sphere area px +\\| fragments/area +\\|[^\n]*\n[^\n]*\n\\| generated +\\| +1 \\(R\\) \\|"
    FAIL_REGULAR_EXPRESSION "ERROR: ")
endif ()

# The install tree is usable from another project: install into the build folder, build
# Examples/Cxx/RenderTree against it with find_package(SLIM), render the generated torus.
set(install_check "${CMAKE_BINARY_DIR}/Testing/Temporary/install-check")
add_test(NAME SLIM::Install-FindPackage
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "-DWORK_DIR=${install_check}" "-DTREE=${render_out}/torus.vtp"
    "-DEXAMPLE_FLAGS=${SLIM_SANITIZER_LINK_FLAGS}"
    -P "${CMAKE_SOURCE_DIR}/Testing/CMake/CheckInstall.cmake")
set_tests_properties(SLIM::Install-FindPackage PROPERTIES
  LABELS "install;egl"
  ENVIRONMENT "SLIM_GL_BACKEND=egl;DISPLAY="
  FIXTURES_REQUIRED slim_render_torus
  PASS_REGULAR_EXPRESSION "drew [1-9][0-9]* nodes"
  TIMEOUT 600)

# The Python rendering example on the generated torus, GPU and CPU reference.
add_test(NAME SLIM::Python-ExampleRenderTree
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/render_tree.py"
          "${render_out}/torus.vtp" -o "${render_out}/example.png" --size 160x120 --reference)
set_tests_properties(SLIM::Python-ExampleRenderTree PROPERTIES
  LABELS "python;egl"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION};SLIM_GL_BACKEND=egl;DISPLAY="
  FIXTURES_REQUIRED slim_render_torus
  PASS_REGULAR_EXPRESSION "depths within 0.2% of the diagonal on (99|100)\\.[0-9]+%")
add_test(NAME SLIM::Python-ExampleRenderTreeRefinedColors
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/render_tree.py"
          "${render_out}/torus.vtp" -o "${render_out}/example-refined.png" --size 160x120
          --blend refined --color-by Level --reference)
set_tests_properties(SLIM::Python-ExampleRenderTreeRefinedColors PROPERTIES
  LABELS "python;egl"
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SLIM_PYTHON_DESTINATION};SLIM_GL_BACKEND=egl;DISPLAY="
  FIXTURES_REQUIRED slim_render_torus
  PASS_REGULAR_EXPRESSION "depths within 0.2% of the diagonal on (99|100)\\.[0-9]+%")

# A tree the project fitted, written as .slim2t, reads back without warnings about its
# own structure (#16 item 4): nesting is reported by slim info, not warned about.
add_test(NAME SLIM::Cli-Slim2tOwnTreeNoWarnings
  COMMAND sh -c "\"$1\" convert \"$2\" \"$3\" && \"$1\" info \"$3\" 2>&1"
    sh "$<TARGET_FILE:slim>" "${CMAKE_SOURCE_DIR}/Data/torus.vtp"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/own-tree.slim2t")
set_tests_properties(SLIM::Cli-Slim2tOwnTreeNoWarnings PROPERTIES
  PASS_REGULAR_EXPRESSION "nodes reaching outside their parent's sphere: [0-9]+"
  FAIL_REGULAR_EXPRESSION "[Ww]arning|not inside their parent")

# A .vtp whose Radius array header says NumberOfComponents="-1": VTK 9.1's XML reader
# throws std::length_error. Every command that reads it refuses it in one line (exit 1),
# none aborts.
set(damaged_vtp_out "${CMAKE_CURRENT_BINARY_DIR}/damaged-vtp")
file(MAKE_DIRECTORY "${damaged_vtp_out}")
add_test(NAME SLIM::Cli-NegativeComponentsSetup
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/edit_header.py"
    "${CMAKE_SOURCE_DIR}/Data/torus.vtp" "${damaged_vtp_out}/negative-components.vtp"
    "Name=\"Radius\"" "Name=\"Radius\" NumberOfComponents=\"-1\"")
set_tests_properties(SLIM::Cli-NegativeComponentsSetup PROPERTIES LABELS "cli"
  FIXTURES_SETUP slim_negative_components)
set(negative_vtp "${damaged_vtp_out}/negative-components.vtp")
add_test(NAME SLIM::Cli-NegativeComponentsInfo COMMAND "$<TARGET_FILE:slim>" info "${negative_vtp}")
add_test(NAME SLIM::Cli-NegativeComponentsConvert
  COMMAND "$<TARGET_FILE:slim>" convert "${negative_vtp}" "${damaged_vtp_out}/never.slim2t")
add_test(NAME SLIM::Cli-NegativeComponentsFit
  COMMAND "$<TARGET_FILE:slim>" fit "${negative_vtp}" -o "${damaged_vtp_out}/never.vtp" -q)
add_test(NAME SLIM::Cli-NegativeComponentsRender
  COMMAND "$<TARGET_FILE:slim>" render "${negative_vtp}" -o "${damaged_vtp_out}/never.png")
set_tests_properties(SLIM::Cli-NegativeComponentsInfo SLIM::Cli-NegativeComponentsConvert
  SLIM::Cli-NegativeComponentsFit SLIM::Cli-NegativeComponentsRender PROPERTIES LABELS "cli"
  FIXTURES_REQUIRED slim_negative_components
  PASS_REGULAR_EXPRESSION "slim: [^\n]*negative-components.vtp: cannot be read as VTK XML PolyData: NumberOfComponents=\"-1\" is not a positive integer\n")

# slim fit on generated unit spheres (Testing/Cli/make_points.py): too few points and one
# damaged coordinate are refused in one line; 15 points (the minimum) are fitted.
set(fit_gen "${CMAKE_CURRENT_BINARY_DIR}/fit-generated")
file(MAKE_DIRECTORY "${fit_gen}")
foreach (case IN ITEMS "points3;3" "points14;14" "points15;15" "far1e30;2000;1e30"
    "far1e38;2000;1e38")
  list(GET case 0 name)
  list(REMOVE_AT case 0)
  add_test(NAME SLIM::Cli-FitGenerate-${name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_points.py"
      "${fit_gen}/${name}.xyz" ${case})
  set_tests_properties(SLIM::Cli-FitGenerate-${name} PROPERTIES LABELS "cli"
    FIXTURES_SETUP slim_fit_gen_${name})
  add_test(NAME SLIM::Cli-FitGenerated-${name}
    COMMAND "$<TARGET_FILE:slim>" fit "${fit_gen}/${name}.xyz" -o "${fit_gen}/${name}.vtp" -q)
  set_tests_properties(SLIM::Cli-FitGenerated-${name} PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED slim_fit_gen_${name})
endforeach ()
foreach (n IN ITEMS 3 14)
  set_tests_properties(SLIM::Cli-FitGenerated-points${n} PROPERTIES
    PASS_REGULAR_EXPRESSION "^slim: [^\n]*points${n}.xyz: The input has ${n} point\\(s\\); fitting needs at least 15 [^\n]*\n$")
endforeach ()
set_tests_properties(SLIM::Cli-FitGenerated-points15 PROPERTIES
  PASS_REGULAR_EXPRESSION "input: +[^\n]*points15.xyz \\(15 points[^\n]*\nnodes: +1\n")
foreach (far IN ITEMS 1e30 1e38)
  set_tests_properties(SLIM::Cli-FitGenerated-far${far} PROPERTIES
    PASS_REGULAR_EXPRESSION "^slim: [^\n]*far${far}.xyz: 1 far point\\(s\\) \\(first: point 0\\) make the bounding-box diagonal 1e\\+[0-9]+, [^\n]*\n$")
endforeach ()

# No silent failures (#16 item 5): each failure is the one line "slim: <file or option>:
# <what>" on stderr and exit status 1: no VTK log lines, no banner before it.
set(messages_out "${CMAKE_CURRENT_BINARY_DIR}/messages")
file(MAKE_DIRECTORY "${messages_out}")
file(WRITE "${messages_out}/bad.xyz" "this is not\na point file\n")
file(WRITE "${messages_out}/text.vtp" "not xml at all\n")
set(torus_vtp "${CMAKE_SOURCE_DIR}/Data/torus.vtp")
set(bad_line "line 1: 'this' is not a number\\.")
_slim_bad_argument_test(RenderBadPoints "[^\n]*bad.xyz: ${bad_line}"
  render "${messages_out}/bad.xyz" -o "${messages_out}/never.png")
_slim_bad_argument_test(FitBadPoints "[^\n]*bad.xyz: ${bad_line}"
  fit "${messages_out}/bad.xyz" -o "${messages_out}/never.vtp" -q)
set(no_dir "the folder /no/such/dir does not exist")
_slim_bad_argument_test(RenderMissingFolder "-o /no/such/dir/x.png: ${no_dir}"
  render "${torus_vtp}" -o /no/such/dir/x.png)
_slim_bad_argument_test(RenderBuffersMissingFolder "--buffers /no/such/dir/x.vti: ${no_dir}"
  render "${torus_vtp}" -o "${messages_out}/never.png" --buffers /no/such/dir/x.vti)
_slim_bad_argument_test(FitMissingFolder "-o /no/such/dir/x.vtp: ${no_dir}"
  fit "${CMAKE_SOURCE_DIR}/Data/torus.xyz" -o /no/such/dir/x.vtp -q)
_slim_bad_argument_test(ConvertMissingFolder "/no/such/dir/x.slim2t: ${no_dir}"
  convert "${torus_vtp}" /no/such/dir/x.slim2t)
_slim_bad_argument_test(RenderUnknownImageType
  "-o [^\n]*never.tif: unknown image type '.tif' \\(use .png, .jpg or .jpeg\\)"
  render "${torus_vtp}" -o "${messages_out}/never.tif")
_slim_bad_argument_test(InfoMissingFileOneLine "[^\n]*no-such-tree.vtp: no such file"
  info "${messages_out}/no-such-tree.vtp")
_slim_bad_argument_test(InfoTextVtp "[^\n]*text.vtp: not a VTK XML PolyData \\(.vtp\\) file"
  info "${messages_out}/text.vtp")
_slim_bad_argument_test(RenderTextVtp "[^\n]*text.vtp: not a VTK XML PolyData \\(.vtp\\) file"
  render "${messages_out}/text.vtp" -o "${messages_out}/never.png")
# A .vtp that parses but is not a valid tree: a damaged tree (it has a tree's arrays) keeps
# the reader's reason, in render and compare as in info (it said "unknown extension '.vtp'");
# points with normals are fitted, as `slim fit` takes them; points without are refused.
set(_radius_only_vtp "<?xml version=\"1.0\"?>
<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData><Piece NumberOfPoints=\"2\">
<PointData><DataArray type=\"Float64\" Name=\"Radius\" format=\"ascii\">1 1</DataArray></PointData>
<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0</DataArray></Points>
</Piece></PolyData></VTKFile>
")
file(WRITE "${messages_out}/radius-only.vtp" "${_radius_only_vtp}")
string(REPLACE "Name=\"Radius\" " "Name=\"Weight\" " _no_normals_vtp "${_radius_only_vtp}")
file(WRITE "${messages_out}/no-normals.vtp" "${_no_normals_vtp}")
set(_damaged_tree "[^\n]*radius-only.vtp: not a valid SLIM tree: missing point-data array '[A-Za-z]+'")
_slim_bad_argument_test(RenderDamagedTreeVtp "${_damaged_tree}"
  render "${messages_out}/radius-only.vtp" -o "${messages_out}/never.png")
_slim_bad_argument_test(CompareDamagedTreeVtp "${_damaged_tree}"
  compare "${messages_out}/radius-only.vtp" -o "${messages_out}/never-compare")
_slim_bad_argument_test(RenderVtpWithoutNormals
  "[^\n]*no-normals.vtp: not a valid SLIM tree: [^\n]*; nor oriented points \\(no points or no 'Normals' point array\\)"
  render "${messages_out}/no-normals.vtp" -o "${messages_out}/never.png")
add_test(NAME SLIM::Cli-RenderVtpPointsMake
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_points.py"
    "${messages_out}/sphere-points.vtp" 500)
set_tests_properties(SLIM::Cli-RenderVtpPointsMake PROPERTIES LABELS "cli"
  FIXTURES_SETUP slim_vtp_points)
add_test(NAME SLIM::Cli-RenderVtpPoints
  COMMAND "$<TARGET_FILE:slim>" render "${messages_out}/sphere-points.vtp"
    -o "${messages_out}/sphere-points.png" --size 64x64)
set_tests_properties(SLIM::Cli-RenderVtpPoints PROPERTIES LABELS "cli;egl"
  FIXTURES_REQUIRED slim_vtp_points ENVIRONMENT "SLIM_GL_BACKEND=egl;DISPLAY="
  PASS_REGULAR_EXPRESSION "fitted 500 points -> 1 nodes[^\n]*\n.*wrote [^\n]*sphere-points.png \\(64x64")
# JPEG for .jpg / .jpeg (checked by its magic bytes), PNG for .png.
foreach (ext IN ITEMS jpg JPEG png)
  add_test(NAME SLIM::Cli-RenderImageType-${ext}
    COMMAND sh -c "\"$1\" render \"$2\" -o \"$3\" --size 64x48 --reference >/dev/null && od -An -tx1 -N4 \"$3\""
      sh "$<TARGET_FILE:slim>" "${torus_vtp}" "${messages_out}/torus.${ext}")
endforeach ()
set_tests_properties(SLIM::Cli-RenderImageType-jpg SLIM::Cli-RenderImageType-JPEG PROPERTIES
  LABELS "cli" PASS_REGULAR_EXPRESSION "^ ff d8 ff [0-9a-f][0-9a-f]\n$")
set_tests_properties(SLIM::Cli-RenderImageType-png PROPERTIES
  LABELS "cli" PASS_REGULAR_EXPRESSION "^ 89 50 4e 47\n$")

# Sharp nodes (docs/sharp-features.md) on the shared fandisk: `fit --sharp` makes them and
# says where the tolerance is missed; the authors' formats and the GPU mapper refuse them
# with a message (exit 1), nothing written.
set(slim_fandisk "${SLIM_SHARED_DIR}/data/models/fandisk.obj")
if (EXISTS "${slim_fandisk}")
  add_test(NAME SLIM::Cli-FitSharpFandisk
    COMMAND "$<TARGET_FILE:slim>" fit --sharp -q "${slim_fandisk}" -o "${fit_out}/fandisk-sharp.vtp")
  set_tests_properties(SLIM::Cli-FitSharpFandisk PROPERTIES LABELS "cli"
    FIXTURES_SETUP slim_fit_sharp
    PASS_REGULAR_EXPRESSION "leaves: +[0-9]+ \\([0-9]+ linear, [1-9][0-9]* sharp\\)\n.*written: [^\n]*\nabove tolerance: [0-9]+ points [^\n]*, the worst at \\([^\n]*\\), under [0-9]+ leaves")
  add_test(NAME SLIM::Cli-ConvertSharpToSlim2tRefused
    COMMAND "$<TARGET_FILE:slim>" convert "${fit_out}/fandisk-sharp.vtp" "${fit_out}/never-sharp.slim2t")
  # The GPU mapper draws sharp nodes (docs/sharp-features.md).
  add_test(NAME SLIM::Cli-RenderSharp
    COMMAND "$<TARGET_FILE:slim>" render --size 32x32 "${fit_out}/fandisk-sharp.vtp" -o "${fit_out}/fandisk-sharp.png")
  set_tests_properties(SLIM::Cli-ConvertSharpToSlim2tRefused PROPERTIES LABELS "cli"
    FIXTURES_REQUIRED slim_fit_sharp
    PASS_REGULAR_EXPRESSION "slim: [^\n]*never-sharp.slim2t: the tree has [0-9]+ sharp nodes [^\n]*write .vtp instead; nothing written")
  set_tests_properties(SLIM::Cli-RenderSharp PROPERTIES LABELS "cli;egl"
    FIXTURES_REQUIRED slim_fit_sharp ENVIRONMENT "SLIM_GL_BACKEND=egl;DISPLAY="
    PASS_REGULAR_EXPRESSION "wrote [^\n]*fandisk-sharp.png \\(32x32, vtkSLIMMapper, [0-9]+ nodes"
    FAIL_REGULAR_EXPRESSION "ERR|rror")
endif ()
# Sharp nodes are the default (vtkSLIMFitter::SharpFeatures); the authors' formats cannot
# hold them: `fit -o X.slim2t` fits without them and says so in one line (the Data torus:
# Data/torus.vtp's 780 nodes), and --sharp with such an output, or with a forced degree, is
# refused before anything is read.
_slim_bad_argument_test(FitSharpSlim2tRefused
  "-o never.slim2t: .slim2t cannot hold sharp nodes [^\n]*write .vtp, or fit with --no-sharp; nothing fitted"
  fit points.xyz -o never.slim2t --sharp)
_slim_bad_argument_test(FitSharpSlim2Refused "-o never.slim2: .slim2 cannot hold sharp nodes [^\n]*"
  fit points.xyz -o never.slim2 --sharp)
_slim_bad_argument_test(FitSharpLinearRefused "--sharp needs --degree adaptive [^\n]*"
  fit points.xyz -o never.vtp --sharp --degree linear)
_slim_bad_argument_test(FitSharpAndNoSharp "--sharp: and --no-sharp both given[^\n]*"
  fit points.xyz -o never.vtp --sharp --no-sharp)
add_test(NAME SLIM::Cli-FitSlim2tWithoutSharp
  COMMAND "$<TARGET_FILE:slim>" fit "${CMAKE_SOURCE_DIR}/Data/torus.xyz"
    -o "${data_out}/torus-fit.slim2t" -q)
set_tests_properties(SLIM::Cli-FitSlim2tWithoutSharp PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "slim: .slim2t cannot hold sharp nodes: fitting without them [^\n]*\n.*nodes: +780\nleaves: +560 \\(0 linear\\)\n.*written: [^\n]*torus-fit.slim2t")
if (EXISTS "${slim_fandisk}")
  # Without --sharp, fandisk's fit has sharp leaves: the default.
  add_test(NAME SLIM::Cli-FitDefaultSharp
    COMMAND "$<TARGET_FILE:slim>" fit -q "${slim_fandisk}" -o "${fit_out}/fandisk-default.vtp")
  set_tests_properties(SLIM::Cli-FitDefaultSharp PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "leaves: +[0-9]+ \\([0-9]+ linear, [1-9][0-9]* sharp\\)\n")
endif ()
# `slim polygonize`.
include("${CMAKE_CURRENT_SOURCE_DIR}/SlimPolygonizeTests.cmake")
# `slim compare`.
include("${CMAKE_CURRENT_SOURCE_DIR}/SlimCompareTests.cmake")

# The inspection modes are readable (#16 item 6): --color-by's range over the drawn nodes,
# printed, its legend, a vector array's component or magnitude named; weights not
# saturated; depth over the surface's own range.
add_test(NAME SLIM::Cli-InspectionModes
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/inspection_modes.py"
    "$<TARGET_FILE:slim>" "${CMAKE_SOURCE_DIR}/Data/torus.vtp"
    "${CMAKE_CURRENT_BINARY_DIR}/inspection-modes")
set_tests_properties(SLIM::Cli-InspectionModes PROPERTIES LABELS "cli;egl;python")

# The tests above that run vtkslim in Debian's (not instrumented) Python.
set_property(TEST SLIM::Cli-RenderFitTorus SLIM::Python-ExampleRenderTree
  SLIM::Python-ExampleRenderTreeRefinedColors APPEND PROPERTY
  ENVIRONMENT ${SLIM_PYTHON_TEST_ENVIRONMENT})

# The committed corpus of damaged inputs (Testing/Data/Damaged, #16 item 11), without the
# shared data: each one gets its expected answer as one clean line.
add_test(NAME SLIM::Cli-DamagedCorpus
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/damaged_corpus.py"
    "$<TARGET_FILE:slim>" "${CMAKE_SOURCE_DIR}/Testing/Data/Damaged"
    "${CMAKE_CURRENT_BINARY_DIR}/damaged-corpus")
set_tests_properties(SLIM::Cli-DamagedCorpus PROPERTIES LABELS "cli"
  PASS_REGULAR_EXPRESSION "damaged inputs, 0 failures")
