# Renders the ParaView test scene through the VTK path at times 0 and 1.5, and the
# embedded default scene at its own time without shadow maps (ParaView has none), at a
# quarter of its size:
#   cmake -DSDFTRACE=<sdftrace> -DSCENE=<scene.json> -DOUT=<dir> -P RenderReference.cmake
foreach (_t 0 1.5)
  execute_process(
    COMMAND "${SDFTRACE}" render "${SCENE}" --size 200 200 --time ${_t}
      --out "${OUT}/reference-t${_t}.png"
    RESULT_VARIABLE _rc)
  if (NOT _rc EQUAL 0)
    message(FATAL_ERROR "sdftrace render failed (${_rc}) at time ${_t}")
  endif ()
endforeach ()
execute_process(
  COMMAND "${SDFTRACE}" render --shadows soft --size 200 150 --out "${OUT}/reference-default.png"
  RESULT_VARIABLE _rc)
if (NOT _rc EQUAL 0)
  message(FATAL_ERROR "sdftrace render failed (${_rc}) for the default scene")
endif ()
