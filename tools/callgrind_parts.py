#!/usr/bin/env python3
"""Split a callgrind profile of errant's step into the model's parts (docs/performance.md).

Usage: tools/callgrind_parts.py callgrind.out STEPS [DERIVATIVES]

Reads the raw callgrind output (no callgrind_annotate needed), computes each function's
inclusive instruction count (self + its calls), and prints the parts per step:
tyre (Magic Formula), terrain, the rest of the wheel contact, suspension, body assembly and
solve, steering, the derivative's own kinematics, the RK4 arithmetic, the step's checks, and
the run loop's bookkeeping. The parts are exact only for a build where the part's entry
function is not inlined (see docs/performance.md: the profile build marks them
#[inline(never)]; the generated arithmetic is the same, only the call boundaries move).
"""
import re
import sys
from collections import defaultdict


def parse(path):
    names = {}
    self_cost = defaultdict(int)
    calls = defaultdict(int)  # (caller, callee) -> inclusive
    ncalls = defaultdict(int)
    fn = None
    pending = None  # callee for the next cost line
    total = 0

    def name_of(tok):
        m = re.match(r"\((\d+)\)(?: (.*))?", tok)
        if not m:
            return tok
        if m.group(2):
            names[m.group(1)] = m.group(2)
        return names[m.group(1)]

    for line in open(path, errors="replace"):
        line = line.rstrip("\n")
        if not line:
            continue
        if line.startswith("fn="):
            fn = name_of(line[3:])
        elif line.startswith("cfn="):
            pending = name_of(line[4:])
        elif line.startswith("calls="):
            ncalls[(fn, pending)] += int(line[6:].split()[0])
            pending = ("CALL", pending)
        elif line[0] in "0123456789+-*":
            parts = line.split()
            cost = int(parts[1]) if len(parts) > 1 else 0
            if isinstance(pending, tuple):
                calls[(fn, pending[1])] += cost
                pending = None
            else:
                self_cost[fn] += cost
                total += cost
        elif line.startswith(("cfi=", "cfl=", "fi=", "fe=", "fl=", "ob=", "cob=")):
            pass
    incl = defaultdict(int)
    for f, c in self_cost.items():
        incl[f] += c
    for (a, b), c in calls.items():
        if a != b:
            incl[a] += c
    return total, self_cost, incl, calls, ncalls


def find(d, sub):
    keys = [k for k in d if k and sub in k]
    return keys


def incl_of(incl, sub):
    return sum(incl[k] for k in find(incl, sub))


def calls_into(calls, callee_sub, caller_sub=None):
    return sum(
        c
        for (a, b), c in calls.items()
        if b and callee_sub in b and (caller_sub is None or (a and caller_sub in a)) and a != b
    )


def main():
    path, steps = sys.argv[1], int(sys.argv[2])
    total, self_cost, incl, calls, ncalls = parse(path)
    deriv = calls_into(calls, "Model::derivative")
    nderiv = sum(n for (a, b), n in ncalls.items() if b and "Model::derivative" in b)
    tyre = calls_into(calls, "tyre::forces")
    terrain_c = calls_into(calls, "Terrain::sample", "wheel::contact")
    contact = calls_into(calls, "wheel::contact")
    susp = calls_into(calls, "Suspension::forces_n", "Model::derivative")
    solve = calls_into(calls, "BodySystem::solve", "Model::derivative")
    assemble = sum(
        calls_into(calls, n, "Model::derivative")
        for n in ["BodySystem::new", "BodySystem::add_wheel", "BodySystem::add_force_at",
                  "BodySystem::add_moment", "body::quaternion_rate"]
    )
    steer = calls_into(calls, "SteeringSystem::acceleration", "Model::derivative")
    barrier = calls_into(calls, "barrier::", "Model::derivative")
    rk4 = calls_into(calls, "integrator::rk4_step", "Model::step")
    step = calls_into(calls, "Model::step")
    main_incl = incl_of(incl, "profile::main")
    own = deriv - contact - susp - solve - assemble - steer - barrier
    rows = [
        ("tyre (Magic Formula, tyre::forces)", tyre),
        ("terrain (Terrain::sample, 2 per wheel)", terrain_c),
        ("wheel contact, the rest (plane, slips, twist, moments)", contact - tyre - terrain_c),
        ("suspension (Suspension::forces_n)", susp),
        ("body: assembly of the 6x6 system", assemble),
        ("body: Cholesky solve", solve),
        ("steering (SteeringSystem::acceleration)", steer),
        ("barrier contact forces (full contact)", barrier),
        ("derivative's own (rotations, wheel kinematics, gyro, sin/cos of steer)", own),
        ("RK4 arithmetic (rk4_step less its derivatives)", rk4 - deriv_from(calls, "integrator::rk4_step")),
        ("step: finite check, renormalise", step - rk4),
        ("run loop (samples, digest, contact points, watch, crossings)", main_incl - step),
    ]
    print(f"{path}: {total} Ir, {steps} steps, {nderiv} derivatives")
    print(f"  derivative: {deriv / max(nderiv, 1):.0f} Ir each; per step (all parts): {main_incl / steps:.0f} Ir")
    print(f"  {'part':72s} {'Ir/step':>9s} {'share':>6s}")
    for name, c in rows:
        print(f"  {name:72s} {c / steps:9.0f} {100.0 * c / main_incl:5.1f}%")
    libm = defaultdict(int)
    for (a, b), c in calls.items():
        if b and b.startswith("libm::") and a and not a.startswith("libm::"):
            libm[b.split("::")[-1]] += c
    for (a, b), n in ncalls.items():
        pass
    print("  libm, inclusive, per step: " + ", ".join(
        f"{k} {v / steps:.0f}" for k, v in sorted(libm.items(), key=lambda kv: -kv[1])))
    print(f"  libm total: {sum(libm.values()) / steps:.0f} Ir/step ({100.0 * sum(libm.values()) / main_incl:.1f}%)")
    nl = defaultdict(int)
    for (a, b), n in ncalls.items():
        if b and b.startswith("libm::") and a and not a.startswith("libm::"):
            nl[b.split("::")[-1]] += n
    print("  libm calls per derivative: " + ", ".join(
        f"{k} {v / max(nderiv, 1):.1f}" for k, v in sorted(nl.items(), key=lambda kv: -kv[1])))


def deriv_from(calls, caller):
    return calls_into(calls, "Model::derivative", caller)


if __name__ == "__main__":
    main()
