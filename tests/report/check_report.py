#!/usr/bin/python3
"""Checks DIR/report.html of `wheelset paper` (docs/figures.md), run by CTest.

  check_report.py --dir STUDY_DIR --docs PROJECT/docs
      report.html opens with the summary of answers, and every answer equals study.json's
      number (the value it carries and the value it shows, to the 4 digits shown); it has
      every section, every figure of the paper (Figs. 5-9) with a caption, the parameter
      table with every parameter of study.json, the table "the paper states / this model
      computes" with a row for every claim of the paper (a reason for every row that
      differs, and the soft-suspension column), and every image, link and anchor in it
      resolves inside the study directory. Every table cell that starts with a number
      carries a unit after it; every cited file is docs/<file>.md of the project and every
      cited section exists in it. Every image is a PNG that is not blank. The first answer is
      the track model's tolerance over every phase (speed, binding criterion, mm), the rigid
      model's answers are labelled as the paper's model, and the 0.3 mm row of the comparison
      cites the track model's smallest tolerance from study.json. The section beyond the paper's
      wheelset has a row for each quantity of the real profiles, the irregular track and the car
      (every value cell carrying study.json's number, the paper's model beside it) and a
      sentence for each that cites study.json's numbers. The summary answers the tolerance
      over every phase of each of those stages at each of its speeds, between the track model's
      answers and the paper's model's, with its criterion.
"""
import argparse
import json
import os
import re
import sys
from html.parser import HTMLParser
from urllib.parse import unquote, urlparse

sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "figures"))
from png_check import luma_statistics  # noqa: E402

SECTIONS = ["summary", "contact_models", "parameters", "figures", "comparison", "choices", "supplementary", "files"]
PAPER_FIGURES = ["Fig. 5.", "Fig. 6.", "Fig. 7.", "Fig. 8a.", "Fig. 8b.", "Fig. 9a.", "Fig. 9b."]
# every number and claim of the paper's results section (seed paper, "The Results")
# the soft suspension's value of these claims (docs/stability.md §8: v_cr 54.09 m/s, subcritical)
SOFT = {"v_cr": "v_cr = 54.09 m/s", "subcritical": "subcritical"}
# the answers the summary must give (keys below study.json's "numbers"; prefixes for lists)
ANSWERS = ["track_model.tolerance.allowable.0.e_tol", "v_cr_e0", "hunting_frequency_hz_e0", "v_lim_e0_continuation", "v_lim_e0_ramp", "soft_suspension.v_cr",
           "soft_suspension.v_lim_continuation", "map.gpe_limit_at_speeds.0.gpe_limit",
           "fig9.oor_growth_L.mean_rate_per_km", "fig9.oor_growth_L.distance_to_threshold_km",
           "tolerance.allowable.0.e_tol", "tolerance.violation_probability.0.probability"]
# a shown unit -> the factor to the unit of the number in study.json (SI, or km for *_km)
SHOWN_UNITS = {"m/s": 1.0, "Hz": 1.0, "mm": 1e-3, "km": 1.0, "µm/1000 km": 1e-9, "%": 1e-2, "J": 1.0}
# the units a table cell may carry after its leading number (longest first when matched)
UNITS = ["(no unit)", "(whole number)", "µm/1000 km", "kg m^2", "kg/m^3", "kg/J", "N s/m", "N/m^2", "N/m", "m/s^2",
         "m/s", "Hz", "rad", "deg", "mm", "um", "µm", "km", "kg", "Pa", "J", "N", "m", "s", "%"]
NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
# a leading number or range of numbers ("44.2-52.7 m/s")
LEADING = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)?")
CLAIMS = {"v_cr": "44.2-52.7", "gpe_limit": "0.3 mm", "e_cr": "", "v_cr_shift": "", "v_lim_shift": "",
          "subcritical": "", "psd": "", "periodic_load": "", "wear_growth": "", "egg": "", "gpe_limit_track": "0.3 mm"}
# answers of the rigid model, which the summary labels as the paper's model
RIGID_ANSWERS = ("tolerance.allowable.", "map.gpe_limit_at_speeds.")
PAPERS_MODEL = "the paper's model"


class Report(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.imgs, self.links = set(), [], []
        self.figures, self._fig, self._in_caption = [], None, False
        self.rows, self._row, self._cell = [], None, None
        self.missing = 0
        self.answers = []
        self.text = ""
        self.sentences, self._sentence = {}, None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if a.get("class") == "missing":
            self.missing += 1
        if tag == "p" and a.get("id", "").endswith("_sentence"):
            self._sentence = a["id"]
            self.sentences[self._sentence] = ""
        if tag == "img":
            self.imgs.append(a.get("src", ""))
            if self._fig is not None:
                self._fig["img"] = a.get("src", "")
        elif tag == "a" and "href" in a:
            self.links.append(a["href"])
        elif tag == "figure":
            self._fig = {"caption": "", "img": None}
        elif tag == "figcaption":
            self._in_caption = True
        elif tag == "tr":
            self._row = {"id": a.get("id", ""), "cells": []}
        elif tag in ("td", "th") and self._row is not None:
            self._cell = ""
            if "data-key" in a:
                self.answers.append({"key": a["data-key"], "value": a.get("data-value"), "row": len(self.rows),
                                     "cell": len(self._row["cells"])})

    def handle_endtag(self, tag):
        if tag == "p":
            self._sentence = None
        if tag == "figure" and self._fig is not None:
            self.figures.append(self._fig)
            self._fig = None
        elif tag == "figcaption":
            self._in_caption = False
        elif tag in ("td", "th") and self._row is not None and self._cell is not None:
            self._row["cells"].append(self._cell.strip())
            self._cell = None
        elif tag == "tr" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        self.text += data
        if self._sentence is not None:
            self.sentences[self._sentence] += data
        if self._in_caption and self._fig is not None:
            self._fig["caption"] += data
        if self._cell is not None:
            self._cell += data


def number_at(numbers, key):
    v = numbers
    for part in key.split("."):
        if isinstance(v, list) and part.isdigit() and int(part) < len(v):
            v = v[int(part)]
        elif isinstance(v, dict) and part in v:
            v = v[part]
        else:
            raise KeyError(key)
    return v


def check_answers(r, study):
    """Every answer cell carries study.json's number and shows it in a stated unit."""
    failures = []
    keys = [ans["key"] for ans in r.answers]
    for want in ANSWERS:
        if want not in keys:
            failures.append(f"summary: no answer for {want}")
    for ans in r.answers:
        shown = r.rows[ans["row"]]["cells"][ans["cell"]]
        try:
            v = number_at(study["numbers"], ans["key"])
        except KeyError:
            failures.append(f"summary: {ans['key']} is not in study.json's numbers")
            continue
        if v is None:
            if ans["value"] is not None or shown != "none found":
                failures.append(f"summary: {ans['key']} is null in study.json but shown as {shown!r}")
            continue
        if ans["value"] is None or float(ans["value"]) != float(v):
            failures.append(f"summary: {ans['key']} carries {ans['value']!r}, study.json has {v!r}")
        m = NUMBER.match(shown)
        unit = shown[m.end():].strip() if m else ""
        if not m or unit not in SHOWN_UNITS:
            failures.append(f"summary: {ans['key']} shown as {shown!r}: not a number with a unit of {list(SHOWN_UNITS)}")
            continue
        # 4 significant digits are shown: half a unit of the 4th digit is at most 5e-4 relative
        if abs(float(m.group(0)) * SHOWN_UNITS[unit] - v) > 5e-4 * abs(v):
            failures.append(f"summary: {ans['key']} shown as {shown!r}, study.json has {v!r}")
    return failures


def check_units(r):
    """A table cell that starts with a number states its unit right after it."""
    failures = []
    for row in r.rows:
        for cell in row["cells"]:
            m = LEADING.match(cell)
            if not m:
                continue
            rest = cell[m.end():]
            if not rest.startswith(" ") or not any(
                    rest[1:].startswith(u) and (len(rest) == len(u) + 1 or not rest[1 + len(u)].isalnum())
                    for u in UNITS):
                failures.append(f"table cell {cell[:60]!r}: a number without its unit")
    return failures


def check_citations(text, docs):
    """Every cited .md file is docs/<file>.md of the project; every cited section exists."""
    failures = []
    headings = {}
    for m in re.finditer(r"(\S*?)([\w-]+\.md)\b((?:\s*§\s*[\d.]*\d(?:,\s*)?)*)", text):
        prefix, name, sections = m.group(1), m.group(2), m.group(3)
        path = os.path.join(docs, name)
        if not prefix.endswith("docs/") or not os.path.isfile(path):
            failures.append(f"citation {prefix + name!r}: not a file of the project's docs/")
            continue
        if name not in headings:
            with open(path, encoding="utf-8") as f:
                headings[name] = set(re.findall(r"^#+\s+(\d+(?:\.\d+)*)\.?\s", f.read(), re.M))
        for sec in re.findall(r"§\s*([\d.]*\d)", sections):
            if sec not in headings[name]:
                failures.append(f"citation docs/{name} §{sec}: no such section")
    return failures


def check_track_first(r, study):
    """The first answer is the track model's tolerance over every phase, with its speed, binding
    criterion and unit; the rigid model's answers are labelled as the paper's model; one track
    answer is at the wheel-on-track resonance found from the vertical modes."""
    failures = []
    if not r.answers:
        return ["summary: no answers"]
    first = r.answers[0]
    cells = r.rows[first["row"]]["cells"]
    m = re.fullmatch(r"track_model\.tolerance\.allowable\.(\d+)\.e_tol", first["key"])
    if not m:
        return [f"summary: the first answer is {first['key']}, not the track model's tolerance over every phase"]
    entry = study["numbers"]["track_model"]["tolerance"]["allowable"][int(m.group(1))]
    speed = "%.4g m/s" % entry["speed"]
    if "track model" not in cells[0] or "any mounting phase" not in cells[0] or speed not in cells[0]:
        failures.append(f"summary: the first answer's question {cells[0]!r} does not name the track model, "
                        f"every phase and {speed}")
    if not cells[first["cell"]].endswith(" mm"):
        failures.append(f"summary: the first answer {cells[first['cell']]!r} is not in mm")
    if "binding: " + entry["limited_by"] not in cells[first["cell"] + 1]:
        failures.append(f"summary: the first answer does not give its binding criterion {entry['limited_by']!r}")
    for ans in r.answers:
        question = r.rows[ans["row"]]["cells"][0]
        if ans["key"].startswith(RIGID_ANSWERS) and not question.startswith(PAPERS_MODEL):
            failures.append(f"summary: {ans['key']} ({question!r}) is not labelled as {PAPERS_MODEL!r}")
    tol = study["numbers"]["track_model"]["tolerance"]
    at_res = [e for e in tol["allowable"] if e.get("resonance")]
    if len(at_res) != 1 or at_res[0]["speed"] != tol["resonance_speed"]:
        failures.append(f"track_model.tolerance: no answer at the resonance speed {tol['resonance_speed']!r}")
    return failures


def check_stage_answers(r, study):
    """The summary answers the tolerance over every phase of each stage beyond the paper's
    wheelset that study.json holds (irregular track, real profiles, the car), at each of its
    speeds, after the track model's and before the paper's model's; a stage's speed where no
    GPE is admissible says so with its criterion."""
    n = study["numbers"]
    want = []  # (key, entry, the words its question names)
    for lv, level in enumerate(n.get("irregular_track", {}).get("levels", [])):
        want += [(f"irregular_track.levels.{lv}.allowable.{i}.e_tol", e, ("irregular track", level["irregularity"]))
                 for i, e in enumerate(level["allowable"])]
    want += [(f"real_profiles.allowable.{i}.e_tol", e, ("S1002", "UIC60"))
             for i, e in enumerate(n.get("real_profiles", {}).get("allowable", []))]
    want += [(f"car.allowable.{i}.e_tol", e, ("car",)) for i, e in enumerate(n.get("car", {}).get("allowable", []))]
    if not want:
        return ["summary: study.json holds none of the stages irregular_track, real_profiles, car"]
    failures = []
    summary = {a["key"]: a for a in r.answers if r.rows[a["row"]]["id"] == "" and a["cell"] == 1}
    order = list(summary)
    for key, entry, words in want:
        ans = summary.get(key)
        if ans is None:
            failures.append(f"summary: no answer for {key}")
            continue
        cells = r.rows[ans["row"]]["cells"]
        speed = "%.4g m/s" % entry["speed"]
        if not cells[0].startswith("allowable GPE at " + speed) or "any mounting phase" not in cells[0] or \
                any(w not in cells[0] for w in words):
            failures.append(f"summary: {key}'s question {cells[0]!r} does not name {speed}, every phase and {words}")
        if entry["limited_by"] not in cells[2]:
            failures.append(f"summary: {key} does not give its criterion {entry['limited_by']!r}: {cells[2]!r}")
        if not entry["any"] and "no GPE is admissible" not in cells[2]:
            failures.append(f"summary: {key} has no admissible GPE, its note {cells[2]!r} does not say so")
        track = [k for k in order if k.startswith("track_model.tolerance.allowable.")]
        rigid = [k for k in order if k.startswith("tolerance.allowable.")]
        if track and order.index(key) < order.index(track[-1]) or rigid and order.index(key) > order.index(rigid[0]):
            failures.append(f"summary: {key} is not between the track model's answers and the paper's model's")
    return failures


def check_track_claim(claim_rows, study):
    """The 0.3 mm row cites the track model's smallest tolerance, its speed and criterion from
    study.json, as the report's %g-formatted numbers."""
    cells = claim_rows.get("gpe_limit_track")
    if cells is None or len(cells) != 6:
        return ["claim gpe_limit_track: no complete row"]
    small = study["numbers"]["track_model"]["tolerance"]["smallest"]
    failures = []
    for needle in ("%.3g mm" % (small["e_tol"] * 1e3), "%.4g g m" % small["unbalance_tol_g_m"],
                   "at %.4g m/s" % small["speed"], "limited by " + small["limited_by"]):
        if needle not in cells[2]:
            failures.append(f"claim gpe_limit_track: {needle!r} (study.json) not in {cells[2]!r}")
    if not all(e["e_tol"] is None or e["e_tol"] >= small["e_tol"]
               for e in study["numbers"]["track_model"]["tolerance"]["allowable"]):
        failures.append("claim gpe_limit_track: study.json's smallest tolerance is not the smallest")
    return failures


def g4(v):
    """A number as the report's prose shows it (%.4g)."""
    return "%.4g" % v


def tolerance_text(entry):
    """A tolerance as the report's sentences give it: "x mm (criterion)" or "none (...)"."""
    if entry["e_tol"] is None:
        return "none (" + entry["limited_by"] + " at e = 0)"
    why = "none up to 3 mm" if entry["limited_by"] == "search_end" else entry["limited_by"]
    return g4(entry["e_tol"] * 1e3) + " mm (" + why + ")"


def row_keys(r, row_id):
    """The data-keys of the value cells of the row with this id."""
    for i, row in enumerate(r.rows):
        if row["id"] == row_id:
            return [a["key"] for a in r.answers if a["row"] == i]
    return None


def check_beyond(r, study):
    """Real profiles, the irregular track and the car: every row with the paper's model's key
    beside the stage's own, and each sentence citing study.json's numbers."""
    n = study["numbers"]
    failures = []
    want = {"profiles-v_cr": ["v_cr_e0", "real_profiles.v_cr"],
            "profiles-work": ["fig8.work_per_rev_L", "real_profiles.work_per_rev_L"],
            "car-v_cr": ["v_cr_e0", "car.v_cr"]}
    for i, e in enumerate(n["real_profiles"]["allowable"]):
        cone = [k for k, a in enumerate(n["tolerance"]["allowable"]) if a and a["speed"] == e["speed"]]
        want[f"profiles-tolerance-{i}"] = [f"tolerance.allowable.{cone[0]}.e_tol" if cone else
                                           "real_profiles.cone_allowable.0.e_tol", f"real_profiles.allowable.{i}.e_tol"]
    for i, v in enumerate(n["irregular_track"]["speeds"]):
        k = [j for j, a in enumerate(n["track_model"]["tolerance"]["allowable"]) if a["speed"] == v]
        want[f"irregular-{i}"] = [f"track_model.tolerance.allowable.{k[0]}.e_tol" if k else "?"] + [
            f"irregular_track.levels.{lv}.allowable.{i}.e_tol" for lv in (0, 1)]
    for i, e in enumerate(n["car"]["allowable"]):
        k = [j for j, a in enumerate(n["tolerance"]["allowable"]) if a and a["speed"] == e["speed"]]
        want[f"car-tolerance-{i}"] = [f"tolerance.allowable.{k[0]}.e_tol" if k else "?", f"car.allowable.{i}.e_tol"]
    for row_id, keys in want.items():
        got = row_keys(r, row_id)
        if got is None:
            failures.append(f"beyond: no row {row_id}")
        elif got != keys:
            failures.append(f"beyond: row {row_id} cites {got}, not {keys}")
    single_100 = [a for a in n["tolerance"]["allowable"] if a and a["speed"] == 100.0][0]
    needles = {"real_profiles_sentence": [g4(n["v_cr_e0"]) + " m/s", g4(n["real_profiles"]["v_cr"]) + " m/s",
                                          tolerance_text([a for a in n["real_profiles"]["allowable"]
                                                          if a["speed"] == 100.0][0]),
                                          tolerance_text(single_100), g4(n["real_profiles"]["work_per_rev_L"]) + " J"],
               "irregular_track_sentence": [g4(n["irregular_track"]["speeds"][0]) + " m/s"] + [
                   tolerance_text(lv["allowable"][0]) for lv in n["irregular_track"]["levels"]],
               "car_sentence": [g4(n["car"]["v_cr"]) + " m/s", tolerance_text(n["car"]["allowable"][0]),
                                tolerance_text(single_100)]}
    for sid, wants in needles.items():
        text = " ".join(r.sentences.get(sid, "").split())
        if not text:
            failures.append(f"beyond: no sentence {sid}")
        for w in wants:
            if w not in text:
                failures.append(f"beyond: {sid} does not cite {w!r} (study.json): {text!r}")
    return failures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True)
    ap.add_argument("--docs", required=True, help="the project's docs/ directory")
    a = ap.parse_args()
    report = os.path.join(a.dir, "report.html")
    failures = []
    if not os.path.isfile(report):
        sys.exit(f"FAIL: {report} does not exist")
    with open(report, encoding="utf-8") as f:
        text = f.read()
    r = Report()
    r.feed(text)
    with open(os.path.join(a.dir, "study.json")) as f:
        study = json.load(f)
    for s in SECTIONS:
        if s not in r.ids:
            failures.append(f"section #{s} missing")
    if r.missing:
        failures.append(f"{r.missing} figure(s) marked as not produced")
    captions = [f["caption"] for f in r.figures]
    for label in PAPER_FIGURES:
        hits = [f for f in r.figures if f["caption"].strip().startswith(label)]
        if not hits:
            failures.append(f"{label} not in the report")
        elif not hits[0]["img"]:
            failures.append(f"{label} has no image")
        elif len(hits[0]["caption"]) < len(label) + 40:
            failures.append(f"{label}: caption too short to say what it shows: {hits[0]['caption']!r}")
    for name in list(study["input"]["parameters"]) + ["contact"]:
        if not any(row["cells"][:1] == [name] for row in r.rows):
            failures.append(f"parameter {name} not in the parameter table")
    claim_rows = {row["id"][len("claim-"):]: row["cells"] for row in r.rows if row["id"].startswith("claim-")}
    for cid, needle in CLAIMS.items():
        cells = claim_rows.get(cid)
        if cells is None:
            failures.append(f"claim {cid}: no row in the comparison table")
            continue
        if len(cells) != 6 or not all(cells[:4]) or not cells[5]:
            failures.append(f"claim {cid}: row incomplete {cells}")
            continue
        if cid in SOFT and SOFT[cid] not in cells[5]:
            failures.append(f"claim {cid}: the soft suspension's {SOFT[cid]!r} not stated ({cells[5]!r})")
        if needle and needle not in cells[1]:
            failures.append(f"claim {cid}: the paper's value {needle!r} not stated ({cells[1]!r})")
        if cells[3] == "differs" and not cells[4]:
            failures.append(f"claim {cid}: differs without a reason")
    if text.find('id="summary"') > text.find('id="parameters"'):
        failures.append("the summary of answers does not come first")
    failures += check_answers(r, study)
    failures += check_track_first(r, study)
    failures += check_track_claim(claim_rows, study)
    failures += check_beyond(r, study)
    failures += check_stage_answers(r, study)
    failures += check_units(r)
    failures += check_citations(r.text, a.docs)
    # every image and link resolves
    checked = 0
    for ref in r.imgs + r.links:
        u = urlparse(ref)
        if u.scheme or u.netloc:
            failures.append(f"{ref}: not a relative link (the report must work offline)")
            continue
        if not u.path:
            if u.fragment and u.fragment not in r.ids:
                failures.append(f"#{u.fragment}: anchor does not exist")
            continue
        path = os.path.normpath(os.path.join(a.dir, unquote(u.path)))
        if not path.startswith(os.path.normpath(a.dir)):
            failures.append(f"{ref}: points outside the study directory")
        elif not os.path.isfile(path):
            failures.append(f"{ref}: does not resolve")
        checked += 1
    for src in set(r.imgs):
        path = os.path.join(a.dir, unquote(src))
        if os.path.isfile(path):
            w, h, var, ink = luma_statistics(path, step=4)
            # thresholds of tests/figures/check_figures.py
            if var < 60.0 or ink < 0.003:
                failures.append(f"{src}: blank (variance {var:.1f}, ink {ink:.4f})")
    if failures:
        sys.exit("FAIL:\n  " + "\n  ".join(failures))
    print(f"OK: {len(SECTIONS)} sections, {len(r.figures)} figures ({len(set(r.imgs))} images), "
          f"{len(claim_rows)} claims, {checked} links resolve")


if __name__ == "__main__":
    main()
