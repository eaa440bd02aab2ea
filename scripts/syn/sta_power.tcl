# OpenSTA per-instance power of the mapped wf_top at one clock, in the two runs that simulated toggles
# are applied to by scripts/syn/power_from_activity.py (run by scripts/syn/signoff.sh with lib, netlist
# and period_ns set). Why not `set_power_activity -pins` per net: in the 2019 OpenSTA of Debian that
# option calls a procedure it does not have (get_pins_error), and its activity propagation overwrites
# every pin's activity from the primary inputs anyway, so per-net activities cannot be given to it.
# What is used instead: a cell's internal and switching power are linear in its outputs' toggle rate
# (the energy per transition depends on slew and load, not on the rate), so two runs give each
# instance's power at 0 toggles per cycle (the flops' clock-pin power and leakage, the clock toggles
# at its own rate in both) and at 1 toggle per cycle on every output.
#   wf_power_run idle  /  wf_power_run unit   precede the two `report_power -instances` reports.
read_liberty $lib
read_verilog $netlist
link_design wf_top
create_clock -name clk -period $period_ns [get_ports clk_i]
set cells [get_cells *]
set_power_activity -global -activity 0.0 -duty 0.5
puts "wf_power_run idle"
report_power -digits 6
report_power -instances $cells -digits 6
set_power_activity -global -activity 1.0 -duty 0.5
puts "wf_power_run unit"
report_power -digits 6
report_power -instances $cells -digits 6
