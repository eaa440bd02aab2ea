// wf_fx_resize_bank: unit-test wrapper instantiating wf_fx_resize in every quantization and overflow
// mode for a few shift directions, so one verilated model checks all of them against sc_fixed.
// cfg_i selects the instance: cfg = Geom * NumModes + Ovf * QuantCount + Quant, where Quant and Ovf are
// the mode codes of wf_formats_pkg (0 .. QuantCount-1, 0 .. OvfCount-1).
module wf_fx_resize_bank (
  input  logic               [6:0]  cfg_i,
  input  logic signed        [23:0] in_i,
  output logic signed        [15:0] out_o,
  output logic                      ovf_o
);
  // Geometry 0: 24.12 -> 10.4 (right shift by 8, clips); 1: 24.12 -> 16.11 (shift by 1);
  // 2: 12.2 in the low bits -> 16.6 (left shift by 4).
  localparam int NumGeom  = 3;
  localparam int NumModes = wf_formats_pkg::QuantCount * wf_formats_pkg::OvfCount;
  localparam int NumCfg   = NumGeom * NumModes;

  logic signed [15:0] outs [NumCfg];
  logic               ovfs [NumCfg];

  for (genvar g = 0; g < NumGeom; g++) begin : g_geom
    for (genvar o = 0; o < wf_formats_pkg::OvfCount; o++) begin : g_ovf
      for (genvar q = 0; q < wf_formats_pkg::QuantCount; q++) begin : g_quant
        localparam int Idx  = g * NumModes + o * wf_formats_pkg::QuantCount + q;
        localparam int InW  = (g == 2) ? 12 : 24;
        localparam int InF  = (g == 2) ? 2 : 12;
        localparam int OutW = (g == 0) ? 10 : 16;
        localparam int OutF = (g == 0) ? 4 : ((g == 1) ? 11 : 6);
        logic signed [OutW-1:0] res;
        wf_fx_resize #(
          .InW(InW), .InF(InF), .OutW(OutW), .OutF(OutF), .Quant(q), .Ovf(o)
        ) u_resize (
          .in_i  (in_i[InW-1:0]),
          .out_o (res),
          .ovf_o (ovfs[Idx])
        );
        assign outs[Idx] = 16'(res);
      end
    end
  end

  always_comb begin
    out_o = '0;
    ovf_o = 1'b0;
    for (int i = 0; i < NumCfg; i++) begin
      if (cfg_i == 7'(i)) begin
        out_o = outs[i];
        ovf_o = ovfs[i];
      end
    end
  end
endmodule
