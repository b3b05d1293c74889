#!/usr/bin/python3
"""The SIMD lanes' target code calls nothing but the library's sin and sqrt and the wheel
angle's grid refresh (docs/architecture.md, "Physics for the scalar path and the lanes").

The physics templates are compiled outside Highway's per-target pragma and reach the
target's code only by inlining (TrySteps is flattened). A template or lambda left out of
line (an IPA-SRA clone, a new helper without `inline`, an inliner limit) still computes the
same bits, but it becomes a call from the target code into baseline code: its vector
arguments then go through memory at every stage. Nothing but the object's code shows it, so
this reads the disassembly of lane_step.cpp's object (objdump -dr) and lists every call or
tail jump out of a per-target TrySteps (N_AVX3::TrySteps, N_AVX2::..., N_SSE4::...) whose
target is not allowed: sin (the lanes' rare yaw sine, per lane), cbrt (the Hertz patch's
cube root on a contact table, per lane; TryTableSteps), sqrt (the scalar target's
std::sqrt, whose libm call is the errno path for a negative argument), and
LaneAngleCells::refresh (a lane entering a new grid cell). An indirect call is never allowed.

   check_lane_calls.py OBJDUMP OBJECTS     OBJECTS: ':'-separated, the one of lane_step.cpp is read
   check_lane_calls.py --self-test         the checker on a planted disassembly

Exits 1 with the list of the calls that are not allowed, or when no TrySteps is found."""
import re, subprocess, sys

ALLOWED = (re.compile(r"^sin(@plt)?$"), re.compile(r"^sqrt(@plt)?$"), re.compile(r"^cbrt(@plt)?$"),
           re.compile(r"^_ZN8wheelset5lanes14LaneAngleCells7refreshE"))
# a per-target TrySteps or TryTableSteps, mangled: wheelset::lanes::N_<TARGET>::TrySteps(...)
TRY_STEPS = re.compile(r"^_ZN8wheelset5lanes(\d+)N_[A-Z0-9_]+(8TrySteps|13TryTableSteps)E")
FUNCTION = re.compile(r"^[0-9a-f]+ <(.+)>:$")
INSTRUCTION = re.compile(r"^\s*[0-9a-f]+:\s+(\S+)\s*(.*)$")
RELOCATION = re.compile(r"^\s*[0-9a-f]+:\s+R_X86_64_\S+\s+(\S+?)(?:[-+]0x[0-9a-f]+)?$")
DIRECT = re.compile(r"<([^>+]+)(\+0x[0-9a-f]+)?>")


def is_allowed(symbol):
    return any(p.search(symbol) for p in ALLOWED)


def offending_calls(disassembly):
    """(function, target) of every call or jump out of a TrySteps that is not allowed, and
    the names of the TrySteps found."""
    bad, found = [], []
    function, pending = None, None  # pending: a call/jmp whose target is in the next relocation
    for line in disassembly.splitlines():
        m = FUNCTION.match(line)
        if m:
            function = m.group(1) if TRY_STEPS.match(m.group(1)) else None
            if function:
                found.append(function)
            pending = None
            continue
        if function is None:
            continue
        r = RELOCATION.match(line)
        if r:
            if pending is not None and not is_allowed(r.group(1)):
                bad.append((function, r.group(1)))
            pending = None
            continue
        if pending is not None:  # a call/jmp resolved inside the object: its target is printed
            if pending[1] and pending[1] != function and not is_allowed(pending[1]):
                bad.append((function, pending[1]))
            pending = None
        i = INSTRUCTION.match(line)
        if not i:
            continue
        mnemonic, operands = i.group(1), i.group(2)
        if not (mnemonic.startswith("call") or mnemonic.startswith("jmp")):
            continue
        if operands.startswith("*"):
            # an indirect jump may be a switch's table inside the function; an indirect call
            # always leaves it
            if mnemonic.startswith("call"):
                bad.append((function, "indirect " + operands))
            continue
        d = DIRECT.search(operands)
        pending = (mnemonic, d.group(1) if d else "")
    if pending is not None and pending[1] and pending[1] != function and not is_allowed(pending[1]):
        bad.append((function, pending[1]))
    return bad, found


def self_test():
    """The checker must find a planted call and pass the allowed ones."""
    planted = """
0000000000000000 <_ZN8wheelset5lanes6N_AVX28TryStepsERKNS0_13LaneConstantsERNS0_9LaneBatchE>:
   0:	push   %rbp
   1:	call   6 <_ZN8wheelset5lanes6N_AVX28TryStepsERKNS0_13LaneConstantsERNS0_9LaneBatchE+0x6>
			2: R_X86_64_PLT32	sin-0x4
   6:	call   b <_ZN8wheelset5lanes6N_AVX28TryStepsERKNS0_13LaneConstantsERNS0_9LaneBatchE+0xb>
			7: R_X86_64_PLT32	_ZN8wheelset5lanes14LaneAngleCells7refreshEmd-0x4
   b:	call   10 <_ZN8wheelset5lanes6N_AVX28TryStepsERKNS0_13LaneConstantsERNS0_9LaneBatchE+0x10>
			c: R_X86_64_PLT32	_ZN8wheelset12normal_loadINS_5lanes6N_AVX25LanesEEET_RKT0_.isra.0-0x4
  10:	call   40 <_ZN8wheelset5lanes12_GLOBAL__N_15helperEv>
  15:	call   *%rax
  17:	jmp    *%rdx
  19:	ret

0000000000000040 <_ZN8wheelset5lanes12_GLOBAL__N_15helperEv>:
  40:	call   45 <_ZN8wheelset5lanes12_GLOBAL__N_15helperEv+0x5>
			41: R_X86_64_PLT32	exp-0x4
"""
    bad, found = offending_calls(planted)
    targets = sorted(t for _, t in bad)
    expected = sorted(["_ZN8wheelset12normal_loadINS_5lanes6N_AVX25LanesEEET_RKT0_.isra.0",
                       "_ZN8wheelset5lanes12_GLOBAL__N_15helperEv", "indirect *%rax"])
    if len(found) != 1 or targets != expected:
        print(f"self-test failed: found {found}, offending {targets}, expected {expected}")
        return 1
    print("self-test: the planted calls are found, sin and refresh pass, other functions are not read")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 3:
        print(__doc__)
        return 2
    objdump, objects = argv[1], [o for o in argv[2].split(":") if o.endswith("lane_step.cpp.o") or
                                 o.endswith("lane_step.cpp.obj")]
    if len(objects) != 1:
        print(f"expected one object of lane_step.cpp among the objects, found {objects}")
        return 1
    text = subprocess.run([objdump, "-dr", "--no-show-raw-insn", objects[0]], check=True,
                          capture_output=True, text=True).stdout
    bad, found = offending_calls(text)
    if not found:
        print(f"no per-target TrySteps in {objects[0]}")
        return 1
    for function, target in bad:
        print(f"{function} calls {target}")
    print(f"{len(found)} targets' TrySteps read, {len(bad)} calls not allowed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
