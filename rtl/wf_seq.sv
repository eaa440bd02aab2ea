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

  always_comb begin
    busy_d = busy_q;
    step_d = step_q;
    done_o = 1'b0;
    if (busy_q) begin
      if (step_q == Last) begin
        busy_d = 1'b0;
        step_d = '0;
        done_o = 1'b1;
      end else begin
        step_d = step_q + StepW'(1);
      end
    end else if (start_i) begin
      busy_d = 1'b1;
      step_d = '0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      step_q <= '0;
    end else begin
      busy_q <= busy_d;
      step_q <= step_d;
    end
  end

  assign busy_o = busy_q;
  assign step_o = step_q;
endmodule
