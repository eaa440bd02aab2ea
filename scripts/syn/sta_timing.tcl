# OpenSTA timing of a mapped top (run by scripts/syn/signoff.sh with the variables lib, netlist, top,
# period_ns and blocks set; blocks: name, instance-name prefix pairs): ideal clock, inputs and outputs constrained to the same clock with zero
# external delay, typical corner (the liberty's only one). Prints one "wf_slack NAME SLACK_NS" line per
# block (worst setup slack of paths ending in it) and for the whole design, then the critical path.
read_liberty $lib
read_verilog $netlist
link_design $top
create_clock -name clk -period $period_ns [get_ports clk_i]
set_input_delay 0 -clock clk [delete_from_list [all_inputs] [get_ports clk_i]]
set_output_delay 0 -clock clk [all_outputs]
proc worst_slack {to} {
  set paths [find_timing_paths -path_delay max -to $to -group_count 1]
  if {[llength $paths] == 0} { return "none" }
  return [get_property [lindex $paths 0] slack]
}
set data_pins [all_registers -data_pins]
foreach {name prefix} $blocks {
  set pins {}
  foreach pin $data_pins {
    if {[string match "${prefix}*" [get_full_name $pin]]} { lappend pins $pin }
  }
  if {[llength $pins] == 0} { continue }
  puts "wf_slack $name [worst_slack $pins]"
}
puts "wf_slack total [worst_slack [concat [all_registers -data_pins] [all_outputs]]]"
report_checks -path_delay max -digits 3 -fields {capacitance slew}
