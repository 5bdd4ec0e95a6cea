# Runs flock2 waves on 200-bird versions of the two wave scenes and checks every output.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${FLOCK2} waves --scenes ${SCENES} --out ${OUT} --quiet --threads 2
  --set flock.0.count=200 simulation.duration=4 simulation.settle_time=1
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "flock2 waves failed (${rc}): ${out} ${err}")
endif()
foreach(f summary.csv summary.md waves-flock2/spectrogram.png waves-flock2/se.png
    waves-reynolds/spectrogram.png waves-reynolds/spectrum.csv waves-reynolds/events.csv)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "missing ${OUT}/${f}")
  endif()
endforeach()
message("waves outputs complete")
