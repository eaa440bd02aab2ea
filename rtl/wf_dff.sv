// wf_dff: the datapath's register with an asynchronous active-low reset to RstVal (zero unless given).
// Blocks concatenate their state into one instance (d_i / q_o in the same order), so the flop idiom is
// written once.
module wf_dff #(
  parameter int         W      = 1,
  parameter logic [W-1:0] RstVal = '0   // the value q_o takes while rst_ni is low
) (
  input  logic         clk_i,
  input  logic         rst_ni,
  input  logic [W-1:0] d_i,
  output logic [W-1:0] q_o
);
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      q_o <= RstVal;
    end else begin
      q_o <= d_i;
    end
  end
endmodule
