# pvbatch, pvpython and GUI (`paraview`) tests of the ParaView plugin (label paraview; the
# MPI ones also mpi). They need an X server for ParaView's (X-only) render windows:
#   xvfb-run -a -s "-screen 0 1024x768x24" ctest -L paraview --output-on-failure
# Baselines: Testing/Baselines/ParaView*.png; SDFTRACE_UPDATE_BASELINES=1 rewrites them,
# a missing one fails.
if (NOT SDFTRACE_ENABLE_PARAVIEW)
  return ()
endif ()
find_program(SDFTRACE_PVBATCH pvbatch)
find_program(SDFTRACE_PVPYTHON pvpython)
if (NOT SDFTRACE_PVBATCH OR NOT SDFTRACE_PVPYTHON)
  message(STATUS "SDFTrace: pvbatch or pvpython not found, no ParaView tests")
  return ()
endif ()

set(_pv_dir "${SDFTRACE_TEST_OUTPUT_DIR}/paraview")
file(MAKE_DIRECTORY "${_pv_dir}")
set(_pv_scene "${CMAKE_CURRENT_SOURCE_DIR}/paraview_scene.json")
# The plugin target is defined after Testing/ (Plugin/ParaView): a generator expression
# resolves it at generation time.
set(_pv_args
  --plugin "$<TARGET_FILE:SDFTrace>"
  --scene "${_pv_scene}"
  --baselines "${SDFTRACE_TEST_DATA_DIR}"
  --out "${_pv_dir}")

# The VTK path's frames of the same scene (vtkSDFSceneImporter + vtkSDFMapper, through
# the command-line tool), which the ParaView frames must match.
add_test(NAME sdftrace.paraview.reference
  COMMAND "${CMAKE_COMMAND}"
    "-DSDFTRACE=$<TARGET_FILE:sdftrace>" "-DSCENE=${_pv_scene}" "-DOUT=${_pv_dir}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RenderReference.cmake")
set_tests_properties(sdftrace.paraview.reference PROPERTIES
  LABELS "paraview" TIMEOUT 120 FIXTURES_SETUP sdftrace_paraview_reference)

# pvpython loads the plugin and finds its proxies and the representation type.
add_test(NAME sdftrace.paraview.pvpython
  COMMAND "${SDFTRACE_PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/test_load_plugin.py" ${_pv_args})

# pvbatch renders the scene, follows the animation time, runs the SDF filters and
# mixes the SDF with a mesh; compared with baselines and the VTK path.
add_test(NAME sdftrace.paraview.render
  COMMAND "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/test_render.py" ${_pv_args}
    --reference "t0=${_pv_dir}/reference-t0.png"
    --reference "t1.5=${_pv_dir}/reference-t1.5.png")
set_tests_properties(sdftrace.paraview.render PROPERTIES
  FIXTURES_REQUIRED sdftrace_paraview_reference)

# "SDF Scene" reads a scene as the command line does: the default scene's time starts the
# animation, and with sdftrace.show_scene (the sdftrace package: PYTHONPATH, so with
# SDFTRACE_ENABLE_PYTHON) its props, camera, lights and material give the frame of
# `sdftrace render`.
find_program(SDFTRACE_MPIEXEC NAMES mpiexec mpirun)
if (SDFTRACE_ENABLE_PYTHON)
  add_test(NAME sdftrace.paraview.scene
    COMMAND "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_scene.py" ${_pv_args}
      --reference "default=${_pv_dir}/reference-default.png")
  set_tests_properties(sdftrace.paraview.scene PROPERTIES
    LABELS "paraview" TIMEOUT 300 FIXTURES_REQUIRED sdftrace_paraview_reference
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}")
  # The same on two ranks: the props are rank 0's piece only, the frame composited.
  if (SDFTRACE_MPIEXEC)
    add_test(NAME sdftrace.paraview.scene.np2
      COMMAND "${SDFTRACE_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
        "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/test_scene.py" ${_pv_args}
        --reference "default=${_pv_dir}/reference-default.png")
    set_tests_properties(sdftrace.paraview.scene.np2 PROPERTIES
      LABELS "paraview;mpi" TIMEOUT 300 PROCESSORS 2
      FIXTURES_REQUIRED sdftrace_paraview_reference
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}")
  endif ()
endif ()

# One pvbatch script each, sdftrace.paraview.<name> runs test_<name>.py:
# - state: a saved state with SDF proxies reloads and renders the same frame;
# - pipeline: sampling, meshing, mesh accuracy and OpenVDB proxies after the SDF Scene
#   source;
# - level_set: an image of distances (SDF Sample of a sphere) through SDF Level Set, shown
#   as SDF Surface, renders like the analytic sphere;
# - integration: the SDF Surface in ParaView's view: cell and point selection by its traced
#   pixels, translucency under depth peeling, eye-dome lighting and multisampling against
#   meshes.
foreach (_pv_test IN ITEMS state pipeline level_set integration)
  add_test(NAME sdftrace.paraview.${_pv_test}
    COMMAND "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_${_pv_test}.py" ${_pv_args})
endforeach ()

# The README's pvbatch example as written (the README shows the script verbatim).
add_test(NAME sdftrace.paraview.example
  COMMAND "${SDFTRACE_PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/test_example.py" --pvbatch "${SDFTRACE_PVBATCH}"
    --plugin "$<TARGET_FILE:SDFTrace>" --out "${_pv_dir}")

# The ParaView GUI itself (`paraview --script=gui_scene.py --exit`): its screenshot of an
# SDF beside a mesh equals the pvbatch frame of the same script, and the state it saves
# reloads in pvbatch to that frame (RunParaViewGUI.cmake, test_gui.py).
find_program(SDFTRACE_PARAVIEW_GUI paraview)
find_program(SDFTRACE_XVFB_RUN xvfb-run)
if (SDFTRACE_PARAVIEW_GUI)
  add_test(NAME sdftrace.paraview.gui
    COMMAND "${CMAKE_COMMAND}"
      "-DPARAVIEW=${SDFTRACE_PARAVIEW_GUI}" "-DPVBATCH=${SDFTRACE_PVBATCH}"
      "-DPLUGIN=$<TARGET_FILE:SDFTrace>" "-DSCENE=${_pv_scene}"
      "-DTESTS=${CMAKE_CURRENT_SOURCE_DIR}" "-DOUT=${_pv_dir}/gui"
      "-DXVFB_RUN=${SDFTRACE_XVFB_RUN}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunParaViewGUI.cmake")
  set_tests_properties(sdftrace.paraview.gui PROPERTIES LABELS "paraview" TIMEOUT 900)
else ()
  message(STATUS "SDFTrace: no paraview executable, no GUI test")
endif ()

set_tests_properties(sdftrace.paraview.pvpython sdftrace.paraview.render
  sdftrace.paraview.state sdftrace.paraview.pipeline sdftrace.paraview.level_set
  sdftrace.paraview.integration sdftrace.paraview.example
  PROPERTIES LABELS "paraview" TIMEOUT 300)

# Two ranks composited by IceT equal the one-rank baseline.
if (SDFTRACE_MPIEXEC)
  add_test(NAME sdftrace.paraview.mpi
    COMMAND "${SDFTRACE_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
      "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_render.py" ${_pv_args} --mpi)
  set_tests_properties(sdftrace.paraview.mpi PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 300)
endif ()

# Distributed sampling, meshing and OpenVDB export: a one-rank run checks and saves its
# results (fixtures), the 2- and 4-rank runs check that each rank computed a piece and
# that the gathered results equal the saved ones exactly. The particle filter the same
# way (each rank simulates its share of the balls).
set(_pv_ref "${_pv_dir}/mpi-reference")
find_program(SDFTRACE_VDB_PRINT vdb_print)
set(_vdb_print_arg)
if (SDFTRACE_VDB_PRINT)
  set(_vdb_print_arg --vdb-print "${SDFTRACE_VDB_PRINT}")
endif ()
add_test(NAME sdftrace.paraview.split.np1
  COMMAND "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_split.py" ${_pv_args} ${_vdb_print_arg}
    --reference-dir "${_pv_ref}" --write-reference --ranks 1)
set_tests_properties(sdftrace.paraview.split.np1 PROPERTIES
  LABELS "paraview" TIMEOUT 300 FIXTURES_SETUP sdftrace_paraview_split_reference)
if (SDFTRACE_ENABLE_PARTICLES)
  add_test(NAME sdftrace.paraview.particles
    COMMAND "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_particles.py" ${_pv_args}
      --reference-dir "${_pv_ref}" --write-reference --ranks 1)
  set_tests_properties(sdftrace.paraview.particles PROPERTIES
    LABELS "paraview" TIMEOUT 300 FIXTURES_SETUP sdftrace_paraview_particles_reference)
endif ()
if (SDFTRACE_MPIEXEC)
  foreach (_np IN ITEMS 2 4)
    add_test(NAME sdftrace.paraview.split.np${_np}
      COMMAND "${SDFTRACE_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${_np}
        "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_split.py" ${_pv_args} ${_vdb_print_arg}
        --reference-dir "${_pv_ref}" --ranks ${_np})
    set_tests_properties(sdftrace.paraview.split.np${_np} PROPERTIES
      LABELS "paraview;mpi" TIMEOUT 600 PROCESSORS 2
      FIXTURES_REQUIRED sdftrace_paraview_split_reference)
  endforeach ()
  # The README's big-job script, small, on two ranks: a .pvti of two pieces and a .vdb
  # (with SDFTRACE_ENABLE_OPENVDB).
  set(_pv_job_vdb_args)
  if (SDFTRACE_ENABLE_OPENVDB)
    set(_pv_job_vdb_args --voxel-size 0.05 --vdb "${_pv_dir}/mpi-job.vdb")
  endif ()
  add_test(NAME sdftrace.paraview.mpi.job
    COMMAND "${SDFTRACE_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
      "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Examples/ParaView/sdf_mpi_job.py" --plugin "$<TARGET_FILE:SDFTrace>"
      --scene "${_pv_scene}" --dims 24 24 24 --vti "${_pv_dir}/mpi-job.pvti"
      ${_pv_job_vdb_args} --check)
  set_tests_properties(sdftrace.paraview.mpi.job PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 300 PROCESSORS 2 PASS_REGULAR_EXPRESSION "checked: 2 ranks")
  if (SDFTRACE_ENABLE_PARTICLES)
    foreach (_np IN ITEMS 2 4)
      add_test(NAME sdftrace.paraview.particles.np${_np}
        COMMAND "${SDFTRACE_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${_np}
          "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/test_particles.py" ${_pv_args}
          --reference-dir "${_pv_ref}" --ranks ${_np})
      set_tests_properties(sdftrace.paraview.particles.np${_np} PROPERTIES
        LABELS "paraview;mpi" TIMEOUT 600 PROCESSORS 2
        FIXTURES_REQUIRED sdftrace_paraview_particles_reference)
    endforeach ()
  endif ()
endif ()

# MPI runs that cannot hang (label mpi):
# - mpi.xreset: under an X server of its own that resets when its last client leaves
#   (xvfb-run without -noreset), pvbatch opens and closes 40 render windows after loading
#   the plugin on 2 ranks; the plugin's held X connection keeps the server from resetting,
#   without which VTK aborts ("bad X server connection");
# - mpi.writer_error: rank 1 of 2 cannot read the scene; the SDF OpenVDB writer ends on
#   both ranks with an error naming rank 1 instead of rank 0 waiting for it;
# - mpi.stress.short: the stress (mpi_stress.py) in short: 2 runs each at 2 and 3 ranks,
#   of mpi_render.py (an SDF Surface beside a mesh, composited by IceT) and of the README's
#   example under an X server without -noreset, each run with a 150 s timeout, after which
#   its log gets every rank's stacks (gdb) and the run fails.
# The whole stress, 100 runs per number of ranks (2, 3, 4) of the split, render, mpi and
# example cases, is the target sdftrace_mpi_stress (`cmake --build build --target
# sdftrace_mpi_stress`, under its own xvfb-run, about 2 hours on the 2-core VM) and, with
# -DSDFTRACE_MPI_STRESS=ON, the test sdftrace.paraview.mpi.stress (label mpi-stress only:
# `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest -L mpi-stress`). Logs of failed
# runs: ${_pv_dir}/mpi-stress*/runs/, a summary in summary.txt there.
find_program(SDFTRACE_XVFB_RUN xvfb-run)
if (SDFTRACE_MPIEXEC AND SDFTRACE_XVFB_RUN)
  set(_pv_mpirun "${SDFTRACE_MPIEXEC}" --allow-run-as-root --oversubscribe)
  add_test(NAME sdftrace.paraview.mpi.xreset
    COMMAND "${SDFTRACE_XVFB_RUN}" -a -s "-screen 0 640x480x24" ${_pv_mpirun} -np 2
      "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/mpi_xreset.py" --plugin "$<TARGET_FILE:SDFTrace>")
  set_tests_properties(sdftrace.paraview.mpi.xreset PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 300 PROCESSORS 2)

  if (SDFTRACE_ENABLE_OPENVDB)
    # MPMD: rank 0 in a folder with scene.json, rank 1 in one without.
    set(_pv_err "${_pv_dir}/mpi-writer-error")
    file(MAKE_DIRECTORY "${_pv_err}/with-scene" "${_pv_err}/without-scene")
    configure_file("${_pv_scene}" "${_pv_err}/with-scene/scene.json" COPYONLY)
    set(_pv_err_cmd "${SDFTRACE_PVBATCH}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/mpi_writer_error.py" --plugin "$<TARGET_FILE:SDFTrace>"
      --vdb "${_pv_err}/never.vdb")
    add_test(NAME sdftrace.paraview.mpi.writer_error
      COMMAND ${_pv_mpirun} -np 1 -wdir "${_pv_err}/with-scene" ${_pv_err_cmd}
        : -np 1 -wdir "${_pv_err}/without-scene" ${_pv_err_cmd})
    set_tests_properties(sdftrace.paraview.mpi.writer_error PROPERTIES
      LABELS "paraview;mpi" TIMEOUT 180 PROCESSORS 2)
  endif ()

  set(_pv_stress_args "${CMAKE_CURRENT_SOURCE_DIR}/mpi_stress.py"
    --mpiexec "${SDFTRACE_MPIEXEC}" --pvbatch "${SDFTRACE_PVBATCH}"
    --xvfb-run "${SDFTRACE_XVFB_RUN}" ${_vdb_print_arg}
    --plugin "$<TARGET_FILE:SDFTrace>" --scene "${_pv_scene}"
    --baselines "${SDFTRACE_TEST_DATA_DIR}")
  add_test(NAME sdftrace.paraview.mpi.stress.short
    COMMAND "${Python3_EXECUTABLE}" ${_pv_stress_args} --out "${_pv_dir}/mpi-stress-short"
      --np 2,3 --runs 2 --cases render,example --timeout 150)
  set_tests_properties(sdftrace.paraview.mpi.stress.short PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 900 PROCESSORS 2)

  set(SDFTRACE_MPI_STRESS_RUNS 100 CACHE STRING "Runs per number of ranks of the MPI stress")
  set(SDFTRACE_MPI_STRESS_NP "2,3,4" CACHE STRING "Numbers of ranks of the MPI stress")
  set(_pv_stress_full ${_pv_stress_args} --out "${_pv_dir}/mpi-stress"
    --np "${SDFTRACE_MPI_STRESS_NP}" --runs "${SDFTRACE_MPI_STRESS_RUNS}" --timeout 300)
  add_custom_target(sdftrace_mpi_stress
    COMMAND "${SDFTRACE_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset"
      "${Python3_EXECUTABLE}" ${_pv_stress_full}
    DEPENDS SDFTrace
    USES_TERMINAL
    COMMENT "MPI stress: ${SDFTRACE_MPI_STRESS_RUNS} pvbatch runs at ${SDFTRACE_MPI_STRESS_NP} ranks")
  option(SDFTRACE_MPI_STRESS "Add the whole MPI stress as the test sdftrace.paraview.mpi.stress (label mpi-stress)" OFF)
  if (SDFTRACE_MPI_STRESS)
    add_test(NAME sdftrace.paraview.mpi.stress
      COMMAND "${Python3_EXECUTABLE}" ${_pv_stress_full})
    set_tests_properties(sdftrace.paraview.mpi.stress PROPERTIES
      LABELS "mpi-stress" TIMEOUT 36000 PROCESSORS 2)
  endif ()
endif ()
