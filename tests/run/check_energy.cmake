# Runs flock2 energy on 200-bird versions of the three energy scenes and checks every output.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${FLOCK2} energy --scenes ${SCENES} --out ${OUT} --quiet --threads 2
  --set flock.0.count=200 simulation.duration=1.5 simulation.settle_time=0.5
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "flock2 energy failed (${rc}): ${out} ${err}")
endif()
foreach(f table.csv table.md fig5_pmech_vs_speed.png fig6_pturn_vs_speed.png
    energy-flock2/energy_birds.csv energy-kinematic/energy.csv energy-reynolds/energy.csv)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "missing ${OUT}/${f}")
  endif()
endforeach()
file(READ ${OUT}/table.md table)
if(NOT table MATCHES "P_turn")
  message(FATAL_ERROR "table.md has no P_turn row")
endif()
message("energy outputs complete")
