// Self-checking vector bench of the pin-level chip (docs/chip-pins.md, "Vector files"): reads the
// inputs/expect/mask hex files written by `wcefuse vectors`, drives wf_chip one vector per clk_i cycle,
// compares every masked output at the strobe and prints "N vectors, M mismatches"; $fatal on a mismatch.
// Plusargs: +dir=DIR (default .) +n=N (vectors to run, at most Depth). One vector period is 100 time
// units: inputs change at 0, clk_i rises at 50 and falls at 75, outputs are strobed at 90 (the STIL
// WaveformTable of the same files).
module wf_chip_vectors_tb #(
  parameter int Depth = 1024
);
  localparam int InPins  = 4;   // rst_ni, spi_sck_i, spi_csn_i, spi_mosi_i (bits 0..3)
  localparam int OutPins = 2;   // spi_miso_o, irq_o (bits 0..1)
  localparam int MaxReports = 20;

  logic [3:0] in_mem   [Depth];
  logic [3:0] exp_mem  [Depth];
  logic [3:0] mask_mem [Depth];

  logic clk, rst_n, sck, csn, mosi;
  logic miso, irq;
  logic [OutPins-1:0] got;

  wf_chip u_chip (
    .clk_i      (clk),
    .rst_ni     (rst_n),
    .spi_sck_i  (sck),
    .spi_csn_i  (csn),
    .spi_mosi_i (mosi),
    .spi_miso_o (miso),
    .irq_o      (irq)
  );
  assign got = {irq, miso};

  string dir;
  int n;
  int mismatches = 0;
  int cycle = 0;
  logic strobe = 1'b0;

  // FSM coverage: which values wf_top's state register took (a hierarchical reference, so this bench
  // runs the RTL; a netlist bench has no state_q). Printed as "fsm states reached: k (values ...)".
  localparam int StateVals = 32;  // more values than wf_top's state_e has
  logic [StateVals-1:0] states_seen = '0;
  always @(posedge clk) begin
    if (!$isunknown(u_chip.u_top.state_q)) states_seen[u_chip.u_top.state_q] = 1'b1;
  end

  // The compare runs in its own process, triggered at the strobe, so it holds no timing control.
  always @(posedge strobe) begin
    for (int k = 0; k < OutPins; k++) begin
      if (mask_mem[cycle][k] && got[k] !== exp_mem[cycle][k]) begin
        mismatches = mismatches + 1;
        if (mismatches <= MaxReports) begin
          $display("mismatch at cycle %0d pin %s: expected %b, got %b", cycle, k == 0 ? "spi_miso_o" : "irq_o",
                   exp_mem[cycle][k], got[k]);
        end
      end
    end
  end

  initial begin
    if (!$value$plusargs("dir=%s", dir)) dir = ".";
    if (!$value$plusargs("n=%d", n)) n = 0;
    if (n > Depth) begin
      $display("wf_chip_vectors_tb: +n=%0d exceeds Depth=%0d", n, Depth);
      $fatal(1);
    end
    if (n > 0) begin
      $readmemh({dir, "/inputs.hex"}, in_mem, 0, n - 1);
      $readmemh({dir, "/expect.hex"}, exp_mem, 0, n - 1);
      $readmemh({dir, "/mask.hex"}, mask_mem, 0, n - 1);
    end
    clk = 1'b0;
    {mosi, csn, sck, rst_n} = 4'b0100;
    for (int i = 0; i < n; i++) begin
      {mosi, csn, sck, rst_n} = in_mem[i][InPins-1:0];
      #50 clk = 1'b1;
      #25 clk = 1'b0;
      #15 cycle = i;
      strobe = 1'b1;
      #5 strobe = 1'b0;
      #5;
    end
    #1;
    begin
      string list;
      int reached;
      list = "";
      reached = 0;
      for (int k = 0; k < StateVals; k++) begin
        if (states_seen[k]) begin
          reached = reached + 1;
          list = {list, $sformatf(" %0d", k)};
        end
      end
      $display("fsm states reached: %0d (state_q values%s)", reached, list);
    end
    $display("%0d vectors, %0d mismatches", n, mismatches);
    if (mismatches != 0) $fatal(1);
    $finish;
  end
endmodule
