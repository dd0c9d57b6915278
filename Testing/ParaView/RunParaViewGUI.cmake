# sdftrace.paraview.gui: the ParaView GUI runs gui_scene.py and exits, then pvbatch
# compares (test_gui.py):
#   cmake -DPARAVIEW=<paraview> -DPVBATCH=<pvbatch> -DPLUGIN=<SDFTrace.so> -DSCENE=<json>
#         -DTESTS=<Testing/ParaView> -DOUT=<dir> [-DXVFB_RUN=<xvfb-run>] -P RunParaViewGUI.cmake
# The GUI uses the X server of DISPLAY (the suite's Xvfb) or, without one, its own
# xvfb-run -a (a free display number). --dr: no user settings, so a developer's ParaView
# settings cannot change the frame.
file(MAKE_DIRECTORY "${OUT}")
foreach (_f gui.png gui.pvsm gui-time.txt gui-done.txt)
  file(REMOVE "${OUT}/${_f}")
endforeach ()
set(_gui "${PARAVIEW}" --dr "--script=${TESTS}/gui_scene.py" --exit)
if (NOT DEFINED ENV{DISPLAY} OR "$ENV{DISPLAY}" STREQUAL "")
  if (NOT XVFB_RUN)
    message(FATAL_ERROR "no DISPLAY and no xvfb-run: the ParaView GUI needs an X server")
  endif ()
  set(_gui "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset" ${_gui})
endif ()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env SDFTRACE_GUI_RUN=1 "SDFTRACE_GUI_PLUGIN=${PLUGIN}"
    "SDFTRACE_GUI_SCENE=${SCENE}" "SDFTRACE_GUI_TESTS=${TESTS}" "SDFTRACE_GUI_OUT=${OUT}"
    ${_gui}
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err TIMEOUT 500)
message("${_out}${_err}")
if (NOT _rc EQUAL 0)
  message(FATAL_ERROR "the ParaView GUI failed (${_rc})")
endif ()
# The GUI exits 0 even when its script raised: the script's last act is the marker.
if (NOT EXISTS "${OUT}/gui-done.txt")
  message(FATAL_ERROR "the GUI's script did not finish (no ${OUT}/gui-done.txt)")
endif ()
execute_process(
  COMMAND "${PVBATCH}" --force-offscreen-rendering "${TESTS}/test_gui.py"
    --plugin "${PLUGIN}" --scene "${SCENE}" --out "${OUT}"
  RESULT_VARIABLE _rc TIMEOUT 400)
if (NOT _rc EQUAL 0)
  message(FATAL_ERROR "pvbatch's comparison with the GUI failed (${_rc})")
endif ()
