# `slim polygonize` (vtkSLIMPolygonizer): each mesh format is written; bad arguments and
# resolutions beyond the memory limit are refused with one line and exit status 1.
set(_slim_poly_tree "${CMAKE_SOURCE_DIR}/Data/torus.vtp")
set(_slim_poly_out "${CMAKE_CURRENT_BINARY_DIR}/polygonize")
file(MAKE_DIRECTORY "${_slim_poly_out}")
set(_slim_poly_summary
  "^input: [^\n]*780 nodes[^\n]*\nvoxel size: [^\n]*\ntriangles: +[1-9][0-9]+ [^\n]*\nseconds: [^\n]*\nwritten: [^\n]*")
foreach (ext IN ITEMS vtp ply stl obj)
  _slim_exit_status_test(Polygonize_${ext} "${_slim_poly_summary}torus\\.${ext}\nexit status: 0\n$"
    polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/torus.${ext}" --cells 48)
endforeach ()
_slim_exit_status_test(PolygonizeVoxelSize "${_slim_poly_summary}\nexit status: 0\n$"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/voxel.vtp" --voxel-size 0.05)
_slim_exit_status_test(PolygonizeRelativeVoxelSize "${_slim_poly_summary}\nexit status: 0\n$"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/relative.vtp" --relative-voxel-size 0.02)
_slim_bad_argument_test(PolygonizeNoOutput "--output is required" polygonize "${_slim_poly_tree}")
_slim_bad_argument_test(PolygonizeFormat "-o [^\n]*torus\\.xyz: unknown mesh format \\(use \\.vtp, \\.ply, \\.stl or \\.obj\\)"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/torus.xyz")
foreach (value IN ITEMS nan inf 0 0.5 -3 abc)
  _slim_bad_argument_test(PolygonizeCells_${value}
    "--cells: must be a finite number in \\[1, 10000000\\], got ${value}"
    polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/never.vtp" --cells ${value})
endforeach ()
_slim_bad_argument_test(PolygonizeVoxelSizeNegative "--voxel-size: must be a finite number > 0, got -1"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/never.vtp" --voxel-size -1)
_slim_bad_argument_test(PolygonizeRelativeZero "--relative-voxel-size: must be a finite number in \\(0, 1\\], got 0"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/never.vtp" --relative-voxel-size 0)
_slim_bad_argument_test(PolygonizeTwoSizes "--cells excludes --voxel-size"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/never.vtp" --cells 64 --voxel-size 0.1)
_slim_bad_argument_test(PolygonizeMissing "[^\n]*missing\\.vtp: no such file"
  polygonize "${_slim_poly_out}/missing.vtp" -o "${_slim_poly_out}/never.vtp")
_slim_bad_argument_test(PolygonizeNoFolder "-o [^\n]*/no-folder/m\\.ply: the folder [^\n]*/no-folder does not exist"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/no-folder/m.ply")
# Absurd resolutions: refused from the memory estimate, before anything is allocated.
_slim_bad_argument_test(PolygonizeAbsurdCells
  "[^\n]*torus\\.vtp: the voxel size [^\n]* needs about [^\n]* MiB, more than the limit of 4096 MiB \\(MaximumMemory\\): use a larger voxel size"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/never.vtp" --cells 1000000)
_slim_bad_argument_test(PolygonizeMemoryLimit
  "[^\n]*torus\\.vtp: the voxel size [^\n]* needs about [^\n]* MiB, more than the limit of 1 MiB \\(MaximumMemory\\): use a larger voxel size"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/never.vtp" --cells 512 --max-memory 1)
_slim_bad_argument_test(PolygonizeAxisLimit
  "[^\n]*torus\\.vtp: the voxel size [^\n]* gives [^\n]* cells along an axis, more than the 1048574 the polygonizer supports: use a larger voxel size"
  polygonize "${_slim_poly_tree}" -o "${_slim_poly_out}/never.vtp" --cells 9000000)
