#!/usr/bin/env python3
"""Prints the micro-program case body of rtl/wf_ahrs.sv (the ROM) from the AHRS operation list below,
which follows model/datapath/ahrs.cpp product for product. Paste its output between "case (pc_q)" and
"default:" in wf_ahrs.sv:  python3 rtl/tools/gen_ahrs_rom.py"""
ops = []   # each: dict
def mac(a, b, neg=0, first=0, half=0, shl=0, wr=None, ct='CtRaw'):
    ops.append(dict(op='OpMac', a=a, b=b, neg=neg, first=first, half=half, shl=shl, wr=wr, ct=ct))
def ctl(op, **kw):
    d = dict(op=op); d.update(kw); ops.append(d)
def norm(src, dst):
    """A normalization call, started by the operation before it (in that operation's cycle, unless that
    operation jumps), so the call costs no cycle of its own; the entry itself names src and dst for the
    cycles the normalization runs."""
    ops[-1]['nrm'] = 1
    ctl('OpNorm', src=src, dst=dst)
def jump_with_last(cond, target):
    """A conditional jump taken in the same cycle as the last operation (a MAC or an accept step; a
    normalization: in its last cycle), so it costs no cycle of its own; cond reads inputs and registers,
    the sign of the last MAC's own accumulated value (CondDotNonNeg) or the normalization's zero flag."""
    ops[-1]['jmp'] = (cond, target)
labels = {}
def label(n): labels[n] = len(ops)
def cross(a, b, dst, ct):  # dst = a x b
    for i in range(3):
        j, k = (i+1) % 3, (i+2) % 3
        mac(f'{a}{j}', f'{b}{k}', first=1)
        mac(f'{a}{k}', f'{b}{j}', neg=1, wr=f'{dst}{i}', ct=ct)
def dot(a, b):
    for i in range(3):
        mac(f'{a}{i}', f'{b}{i}', first=1 if i == 0 else 0)
def feedback_body():
    """The feedback of one measurement, once for both (a subroutine): normalize the measurement into V
    (SrcMeas: the accelerometer, or GM in the magnetometer pass), C = V x H (H: HG, or HM in the
    magnetometer pass) with the dot-product sign, C normalized when the dot is negative, |C|^2 and the
    rejection step of the pass; a zero normalized vector exits to L_TH (only GM can be zero here)."""
    label('L_FB')
    norm('SrcMeas', 'DstV')
    jump_with_last('CondNormZero', 'L_TH')  # taken as the normalization ends
    cross('V', 'H', 'C', 'CtUnit')
    dot('V', 'H')
    jump_with_last('CondDotNonNeg', 'L_FB_MAG2')
    norm('SrcC', 'DstC')
    label('L_FB_MAG2')
    dot('C', 'C')
    ctl('OpAccept')
    # the return: the magnetometer pass to L_TH; the accelerometer pass skips the magnetometer when it
    # is zero (the L_MAG test, in the accept cycle; the zero-accelerometer path runs L_MAG's)
    jump_with_last('CondRet', 'L_TH')
def call_feedback():
    """The magnetometer pass of feedback_body, started by the last operation: it starts the
    normalization and jumps to L_FB."""
    ops[-1]['call'] = 'L_FB'
# half gravity
mac('Q1', 'Q3', first=1); mac('Q0', 'Q2', neg=1, wr='HG0', ct='CtUnit')
mac('Q2', 'Q3', first=1); mac('Q0', 'Q1', wr='HG1', ct='CtUnit')
mac('Q0', 'Q0', first=1, half=1); mac('Q3', 'Q3', wr='HG2', ct='CtUnit')
# accelerometer
jump_with_last('CondAccZero', 'L_MAG')
feedback_body()
label('L_MAG')
ctl('OpJmpIf', cond='CondMagZero', target='L_TH')
mac('Q1', 'Q2', first=1); mac('Q0', 'Q3', wr='HM0', ct='CtUnit')
mac('Q0', 'Q0', first=1, half=1); mac('Q2', 'Q2', wr='HM1', ct='CtUnit')
mac('Q2', 'Q3', first=1); mac('Q0', 'Q1', neg=1, wr='HM2', ct='CtUnit')
cross('HG', 'MAG', 'GM', 'CtGm')
call_feedback()
label('L_TH')
for i in range(3):
    mac(f'GYRO{i}', f'GSCALE{i}', first=1, shl=1)
    mac(f'FSUM{i}', 'GAIN', wr=f'TH{i}', ct='CtTh')
# q + q (x) (0, theta)
terms = [
  [('Q0','K2P31',0), ('Q1','TH0',1), ('Q2','TH1',1), ('Q3','TH2',1)],
  [('Q1','K2P31',0), ('Q0','TH0',0), ('Q2','TH2',0), ('Q3','TH1',1)],
  [('Q2','K2P31',0), ('Q0','TH1',0), ('Q1','TH2',1), ('Q3','TH0',0)],
  [('Q3','K2P31',0), ('Q0','TH2',0), ('Q1','TH1',0), ('Q2','TH0',1)],
]
for i, t in enumerate(terms):
    for k, (a, b, n) in enumerate(t):
        mac(a, b, neg=n, first=1 if k == 0 else 0, wr=f'QU{i}' if k == 3 else None, ct='CtQuat' if k == 3 else 'CtRaw')
norm('SrcQu', 'DstQ')
# normalizing q ends the pass (wf_ahrs's write-back state StNormWr ends it), so no OpEnd follows

for name, pc in labels.items():  # a normalization is entered only from the operation that starts it
    assert pc < len(ops) and (ops[pc]['op'] != 'OpNorm' or name == 'L_FB'), name
out = []
for pc, o in enumerate(ops):
    if o['op'] == 'OpMac':
        fields = [f"op = OpMac", f"a_sel = O{o['a']}", f"b_sel = O{o['b']}"]
        if o['neg']: fields.append("neg = 1'b1")
        if o['first']: fields.append("first = 1'b1")
        if o['half']: fields.append("init_half = 1'b1")
        if o['shl']: fields.append("shl = 1'b1")
        if o['b'][0] == 'H' and o['b'][1:].isdigit():  # the pass's half vector: HG, or HM (3 entries up)
            fields[2] = f"b_sel = OHG{o['b'][1:]}"; fields.append("bh = 1'b1")
        if o['wr']:
            fields.append("wr = 1'b1"); fields.append(f"a_dst = 5'(O{o['wr']})"); fields.append(f"ct = {o['ct']}")
    elif o['op'] == 'OpJmpIf':
        fields = [f"op = OpJmpIf", f"cond = {o['cond']}", f"target = PcW'({labels[o['target']]})"]
    elif o['op'] == 'OpNorm':
        fields = [f"op = OpNorm", f"src = {o['src']}", f"dst = {o['dst']}"]
    else:
        fields = [f"op = {o['op']}"]
    if o.get('nrm'):
        fields.append("nrm = 1'b1")
    if 'call' in o:
        fields += ["call = 1'b1", f"target = PcW'({labels[o['call']]})"]
    if 'jmp' in o:
        fields += ["jmp = 1'b1", f"cond = {o['jmp'][0]}", f"target = PcW'({labels[o['jmp'][1]]})"]
    out.append(f"      PcW'({pc}): begin " + "; ".join(fields) + "; end")
print("\n".join(out))
print("// steps", len(ops))
