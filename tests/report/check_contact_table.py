#!/usr/bin/python3
"""Checks the contact-model table of `wheelset paper` (study.json numbers.contact_table,
docs/contact.md) against what it must equal independently of the table's own code. Run by CTest.

  check_contact_table.py --dir STUDY_DIR

- The paper's contact (Vermeulen-Johnson, fixed patch, no spin) is the study itself: its v_cr
  equals v_cr_e0, its GPE limits the tolerance stage's single-phase limits at beta = 45 deg
  (the same bisection, the same point runs), its frictional work Fig. 8's first step: exactly.
- The Hertz patch at e = 0 is the fixed patch (N = N0, docs/model.md §14): v_cr of a Hertz
  row equals that of its fixed row within the two bisections' brackets (2 x 1e-4 m/s).
- Where wheel lift binds, the limit is the analytic e = N0 r0^2 / (m_w v^2) of docs/model.md
  §16.1: it lies in the bisection's final bracket [gpe_limit, next_gpe].
- Every row of every law, patch and spin (where the law has spin) is there, and the
  frictional work is positive.
"""
import argparse
import json
import os
import sys

LAWS_WITH_SPIN = {"kalker_linear", "shen_hedrick_elkins", "polach", "fastsim"}
VCR_BRACKET = 2 * 1e-4  # both searches end on a bracket of vcr_tolerance = 1e-4 m/s (stages.hpp)


def tolerance_limit(numbers, speed):
    for a in numbers["tolerance"]["allowable"]:
        if a and a["speed"] == speed:
            return a["e_limit_beta_45"]
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True)
    a = ap.parse_args()
    with open(os.path.join(a.dir, "study.json")) as f:
        study = json.load(f)
    n, p = study["numbers"], study["input"]["parameters"]
    t = n["contact_table"]
    rows = t["rows"]
    failures = []
    keys = {(r["label"], r["patch"], r["spin"]) for r in rows}
    for r in rows:
        for patch in ("fixed", "hertz"):
            for spin in ((False, True) if r["law"] in LAWS_WITH_SPIN else (False,)):
                if (r["label"], patch, spin) not in keys:
                    failures.append(f"{r['label']}: no row for patch {patch}, spin {spin}")
    paper = rows[0]
    if (paper["law"], paper["patch"], paper["spin"]) != ("vermeulen_johnson", "fixed", False):
        failures.append(f"row 0 is not the paper's contact: {paper['label']}")
    if paper["v_cr"] != n["v_cr_e0"]:
        failures.append(f"paper's contact: v_cr {paper['v_cr']} != v_cr_e0 {n['v_cr_e0']}")
    if paper["work_per_rev_L"] != n["fig8"]["work_per_rev_L"]:
        failures.append(f"paper's contact: work {paper['work_per_rev_L']} != fig8 {n['fig8']['work_per_rev_L']}")
    for lim in paper["gpe_limit"]:
        want = tolerance_limit(n, lim["speed"])
        if want is not None and lim["gpe_limit"] != want:
            failures.append(f"paper's contact at {lim['speed']} m/s: GPE limit {lim['gpe_limit']} != tolerance {want}")
    fixed = {(r["label"], r["spin"]): r for r in rows if r["patch"] == "fixed"}
    lifts = 0
    for r in rows:
        name = f"{r['label']} ({r['patch']}, spin {r['spin']})"
        f = fixed.get((r["label"], r["spin"]))
        if r["patch"] == "hertz" and f is not None:
            if (r["v_cr"] is None) != (f["v_cr"] is None) or (
                    r["v_cr"] is not None and abs(r["v_cr"] - f["v_cr"]) > VCR_BRACKET):
                failures.append(f"{name}: v_cr {r['v_cr']} differs from the fixed patch's {f['v_cr']}")
        if not (r["work_per_rev_L"] is not None and r["work_per_rev_L"] > 0.0):
            failures.append(f"{name}: frictional work {r['work_per_rev_L']}")
        for lim in r["gpe_limit"]:
            if lim["computed"] and lim["any"] and lim["limited_by"] == "lift":
                lifts += 1
                e_lift = p["N0"] * p["r0"] ** 2 / (p["m_w"] * lim["speed"] ** 2)
                if not (lim["gpe_limit"] <= e_lift <= lim["next_gpe"]):
                    failures.append(f"{name} at {lim['speed']} m/s: lift limit {e_lift} outside the bracket "
                                    f"[{lim['gpe_limit']}, {lim['next_gpe']}]")
    if lifts == 0:
        failures.append("no GPE limit bound by wheel lift: the analytic check did not run")
    if failures:
        sys.exit("FAIL:\n  " + "\n  ".join(failures))
    print(f"OK: {len(rows)} contact models, {lifts} lift-bound limits at the analytic value")


if __name__ == "__main__":
    main()
