# OpenSTA power of the mapped wf_top from simulated switching activity (run by scripts/syn/signoff.sh
# with lib, netlist, period_ns and activity set). activity: lines "NET TOGGLES_PER_CYCLE DUTY" from
# scripts/syn/vcd_activity.py; each net's activity is set on every pin of the net. Nets the simulation
# did not see keep OpenSTA's default. Prints the design's report_power, then the per-instance report
# (internal, switching, leakage, total in W, then the name) the per-block sums are made from.
read_liberty $lib
read_verilog $netlist
link_design wf_top
create_clock -name clk -period $period_ns [get_ports clk_i]
set fh [open $activity r]
set n_set 0
set n_missing 0
while {[gets $fh line] >= 0} {
  if {[string index $line 0] == "#"} { continue }
  lassign $line net act duty
  set nets [get_nets -quiet $net]
  if {[llength $nets] == 0} { incr n_missing; continue }
  set pins [get_pins -quiet -of_objects $nets]
  if {[llength $pins] == 0} { continue }
  set_power_activity -pins $pins -activity $act -duty $duty
  incr n_set
}
close $fh
puts "wf_activity nets_set $n_set nets_missing $n_missing"
report_power -digits 6
report_power -instances [get_cells *] -digits 6
