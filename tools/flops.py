#!/usr/bin/env python3
"""Floating-point operations from the machine code, counted by callgrind (docs/performance.md).

Usage:
  tools/flops.py BINARY A.out N_A B.out N_B

A.out and B.out are `valgrind --tool=callgrind --dump-instr=yes --compress-pos=no
--compress-strings=no` profiles of the same BINARY doing N_A and N_B repetitions of the thing
measured (e.g. `profile derivative 10000` and `profile derivative 20000`); their difference
divided by N_B - N_A removes the setup. Every executed instruction of BINARY is joined with
its mnemonic from `objdump -d`; the double-precision arithmetic is counted (scalar *sd: one
op; packed *pd: two) by kind, the rest of the floating-point instructions (moves, compares,
sign masks, conversions) are listed apart and not counted as flops.
"""
import bisect
import re
import subprocess
import sys
from collections import defaultdict

FLOP = {
    "addsd": ("+-", 1), "subsd": ("+-", 1), "mulsd": ("*", 1), "divsd": ("/", 1),
    "sqrtsd": ("sqrt", 1), "minsd": ("min/max", 1), "maxsd": ("min/max", 1),
    "addpd": ("+-", 2), "subpd": ("+-", 2), "mulpd": ("*", 2), "divpd": ("/", 2),
    "sqrtpd": ("sqrt", 2), "minpd": ("min/max", 2), "maxpd": ("min/max", 2),
    "vfmadd": ("fma", 2),
}
OTHER_FP = re.compile(r"^(ucomisd|comisd|cmp\w*sd|cmp\w*pd|andpd|andnpd|orpd|xorpd|cvt\w+|"
                      r"unpck\w+|movsd|movapd|movupd|shufpd|movq|movhpd|movlpd|blendv\w+|roundsd)$")


def mnemonics(binary):
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", binary],
                         capture_output=True, text=True, check=True).stdout
    table = {}
    for line in out.splitlines():
        m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)", line)
        if m:
            table[int(m.group(1), 16)] = m.group(2)
    return table


def symbols(binary):
    out = subprocess.run(["nm", "-C", "-n", binary], capture_output=True, text=True,
                         check=True).stdout
    syms = []
    for line in out.splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[0] and parts[1] in "tTwW":
            syms.append((int(parts[0], 16), parts[2]))
    return syms


def counts(path, binary):
    per_addr = defaultdict(int)
    ob = None
    skip = False
    for line in open(path, errors="replace"):
        if line.startswith("ob="):
            ob = line[3:].strip()
        elif line.startswith("calls="):
            skip = True
        elif line.startswith("0x"):
            if skip:
                skip = False
                continue
            if ob == binary:
                parts = line.split()
                per_addr[int(parts[0], 16)] += int(parts[-1])
    return per_addr


def main():
    binary, a, na, b, nb = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], int(sys.argv[5])
    names = mnemonics(binary)
    ca, cb = counts(a, binary), counts(b, binary)
    n = nb - na
    flops = defaultdict(float)
    other = defaultdict(float)
    syms = symbols(binary)
    starts = [a for a, _ in syms]
    by_group = defaultdict(float)
    instr = 0.0
    for addr in set(ca) | set(cb):
        d = (cb.get(addr, 0) - ca.get(addr, 0)) / n
        instr += d
        mn = names.get(addr, "?")
        base = mn[1:] if mn.startswith("v") and mn[1:] in FLOP else mn
        key = "vfmadd" if mn.startswith("vfmadd") else base
        if key in FLOP:
            kind, w = FLOP[key]
            flops[kind] += d * w
            i = bisect.bisect_right(starts, addr) - 1
            name = syms[i][1] if i >= 0 else "?"
            group = "libm" if name.startswith("libm::") else "errant (inlined glam, core)"
            by_group[group] += d * w
        elif OTHER_FP.match(base):
            other[base] += d
    total = sum(flops.values())
    print(f"per repetition: {instr:.0f} instructions of {binary.split('/')[-1]}")
    print(f"  f64 arithmetic: {total:.0f} flops: " +
          ", ".join(f"{k} {v:.0f}" for k, v in sorted(flops.items(), key=lambda kv: -kv[1])))
    print("  by where: " + ", ".join(f"{k} {v:.0f}" for k, v in by_group.items()))
    print("  other fp instructions (not flops): " +
          ", ".join(f"{k} {v:.0f}" for k, v in sorted(other.items(), key=lambda kv: -kv[1])))


if __name__ == "__main__":
    main()
