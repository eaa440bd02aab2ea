# tb/gate: the gate-level comparison of the mapped chip with the model (docs/silicon.md, "Running the
# sign-off"). test_gate_level maps wf_top to the OSU 0.18 um cells, builds the netlist with Verilator and
# replays golden/traces/line_150mm.csv (500 records) through tb/gate/wf_top_vectors_tb.sv: every output
# field of every record must equal the model's. Label `signoff`, not run by scripts/test.sh: the
# Verilator build of the 47k-cell netlist alone takes 7 CPU-minutes (30 wall-minutes on the shared
# machine). Run it with `ctest --test-dir build -L signoff`.
find_program(WF_VERILATOR verilator)
find_program(WF_YOSYS yosys)
find_program(WF_PYTHON3 python3)
if(WF_VERILATOR AND WF_YOSYS AND WF_PYTHON3)
  add_test(NAME test_gate_level
    COMMAND ${CMAKE_COMMAND} -E env WF_SIGNOFF_EQUIV_TRACE=${PROJECT_SOURCE_DIR}/golden/traces/line_150mm.csv
      WF_SIGNOFF_UNTIL=equivalence WCEFUSE=$<TARGET_FILE:wcefuse>
      bash ${PROJECT_SOURCE_DIR}/scripts/syn/signoff.sh ${CMAKE_CURRENT_BINARY_DIR}/signoff wf_top
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_gate_level PROPERTIES LABELS signoff TIMEOUT 3600)
endif()
