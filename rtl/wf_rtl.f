# The RTL of the chip in compile order (read by tb/cmake/WfVerilate.cmake and scripts/checks/30-rtl.sh).
rtl/wf_fx_resize.sv
rtl/wf_seq.sv
