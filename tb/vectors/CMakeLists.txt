# tb/vectors: the pin-level vector flow (docs/chip-pins.md, "Vector files"): `wcefuse vectors` on the
# first 3 records of golden/traces/corners.csv (42 178 clk cycles: reset, 41 register writes and
# read-backs, 3 samples), the self-checking bench on Verilator (0 mismatches), one flipped expected bit
# and one flipped input bit (both must fail naming cycle and pin), a truncated file (refused by the
# manifest). Cost: one Verilator build of wf_chip + bench (about 1 min on the shared machine) and three
# runs of a few seconds.
find_program(WF_VERILATOR verilator)
find_program(WF_PYTHON3 python3)
# The benches read rtl/wf_formats_pkg.sv: not built for an alternative formats set (cmake/WfFormats.cmake).
if(verilator_FOUND AND WF_VERILATOR AND WF_PYTHON3 AND NOT WF_FORMATS_DEF)  # verilator_FOUND: not with WF_WITH_VERILATOR=OFF
  # The same 3-sample set on Verilator and on Icarus 11 (about 2 CPU-s of vvp per run, three runs;
  # docs/chip-pins.md, "Icarus").
  foreach(sim verilator icarus)
    add_test(NAME test_vectors_${sim}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_vectors.sh $<TARGET_FILE:wcefuse>
        ${PROJECT_SOURCE_DIR}/golden/traces/corners.csv 3 ${CMAKE_CURRENT_BINARY_DIR}/${sim} ${sim}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(test_vectors_${sim} PROPERTIES LABELS cosim TIMEOUT 900
      PASS_REGULAR_EXPRESSION "test_vectors: all cases passed")
  endforeach()
  # Every golden trace's whole vector set on Icarus (docs/chip-pins.md, "Icarus": 1.9 to 3.1 M cycles
  # each, minutes of vvp; one test per trace so `ctest -j2` runs two at once). Label slow.
  foreach(trace corners l_shape line_150mm)
    add_test(NAME test_golden_vectors_icarus_${trace}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_golden_vectors.sh $<TARGET_FILE:wcefuse>
        ${PROJECT_SOURCE_DIR}/golden/traces/${trace}.csv ${CMAKE_CURRENT_BINARY_DIR}/golden_${trace} icarus
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(test_golden_vectors_icarus_${trace} PROPERTIES LABELS slow TIMEOUT 1800
      PASS_REGULAR_EXPRESSION "test_golden_vectors: ${trace}.csv passed on icarus")
  endforeach()
  # The same flow on the mapped netlist of wf_chip (docs/chip-pins.md, "On the gate-level netlist"):
  # label signoff, not run by scripts/test.sh (mapping and the Verilator build of the netlist take tens
  # of minutes on the shared machine). `ctest --test-dir build -L signoff`.
  find_program(WF_YOSYS yosys)
  if(WF_YOSYS)
    add_test(NAME test_gate_vectors
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_gate_vectors.sh $<TARGET_FILE:wcefuse>
        ${PROJECT_SOURCE_DIR}/golden/traces/corners.csv 3 ${CMAKE_CURRENT_BINARY_DIR}/gate
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(test_gate_vectors PROPERTIES LABELS signoff TIMEOUT 5400
      PASS_REGULAR_EXPRESSION "test_vectors: all cases passed")
  endif()
endif()
