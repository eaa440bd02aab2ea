// wf_seq: the step counter every iterative block is built on. start_i (while idle) starts a pass of
// Steps cycles; step_o counts 0 .. Steps-1 while busy_o is high; done_o pulses for one cycle on the last
// step. Blocks decode step_o to steer their shared multiplier and adder, one operation per step.
module wf_seq #(
  parameter int Steps = 4,
  localparam int StepW = (Steps > 1) ? $clog2(Steps) : 1
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             start_i,
  output logic             busy_o,
  output logic [StepW-1:0] step_o,
  output logic             done_o
);
  localparam logic [StepW-1:0] Last = StepW'(Steps - 1);

  logic             busy_q, busy_d;
  logic [StepW-1:0] step_q, step_d;

  // Continuous assignments, not an always_comb that sets defaults and then overrides them: in Icarus 11
  // the intermediate values are events that wake the blocks reading done_o, and two such blocks woke each
  // other for ever (docs/chip-pins.md, "Icarus").
  logic at_last;
  assign at_last = (step_q == Last);
  assign done_o  = busy_q && at_last;
  assign busy_d  = busy_q ? !at_last : start_i;
  assign step_d  = busy_q ? (at_last ? '0 : step_q + StepW'(1)) : (start_i ? '0 : step_q);

  wf_dff #(.W(1 + StepW)) u_state (
    .clk_i, .rst_ni,
    .d_i ({busy_d, step_d}),
    .q_o ({busy_q, step_q})
  );

  assign busy_o = busy_q;
  assign step_o = step_q;
endmodule
