#!/usr/bin/python3
"""Checks DIR/report.html of `wheelset paper` (docs/figures.md), run by CTest.

  check_report.py --dir STUDY_DIR
      report.html has every section, every figure of the paper (Figs. 5-9) with a caption,
      the parameter table with every parameter of study.json, the table "the paper states /
      this model computes" with a row for every claim of the paper (and a reason for every
      row that differs), and every image, link and anchor in it resolves. Every image is a
      PNG that is not blank.
"""
import argparse
import json
import os
import sys
from html.parser import HTMLParser
from urllib.parse import unquote, urlparse

sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "figures"))
from png_check import luma_statistics  # noqa: E402

SECTIONS = ["parameters", "figures", "comparison", "choices", "supplementary", "files"]
PAPER_FIGURES = ["Fig. 5.", "Fig. 6.", "Fig. 7.", "Fig. 8a.", "Fig. 8b.", "Fig. 9a.", "Fig. 9b."]
# every number and claim of the paper's results section (seed paper, "The Results")
CLAIMS = {"v_cr": "44.2-52.7", "gpe_limit": "0.3 mm", "e_cr": "", "v_cr_shift": "", "v_lim_shift": "",
          "subcritical": "", "psd": "", "periodic_load": "", "wear_growth": "", "egg": ""}


class Report(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.imgs, self.links = set(), [], []
        self.figures, self._fig, self._in_caption = [], None, False
        self.rows, self._row, self._cell = [], None, None
        self.missing = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if a.get("class") == "missing":
            self.missing += 1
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

    def handle_endtag(self, tag):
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
        if self._in_caption and self._fig is not None:
            self._fig["caption"] += data
        if self._cell is not None:
            self._cell += data


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True)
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
    for name in study["parameters"]:
        if not any(row["cells"][:1] == [name] for row in r.rows):
            failures.append(f"parameter {name} not in the parameter table")
    claim_rows = {row["id"][len("claim-"):]: row["cells"] for row in r.rows if row["id"].startswith("claim-")}
    for cid, needle in CLAIMS.items():
        cells = claim_rows.get(cid)
        if cells is None:
            failures.append(f"claim {cid}: no row in the comparison table")
            continue
        if len(cells) != 5 or not all(cells[:4]):
            failures.append(f"claim {cid}: row incomplete {cells}")
            continue
        if needle and needle not in cells[1]:
            failures.append(f"claim {cid}: the paper's value {needle!r} not stated ({cells[1]!r})")
        if cells[3] == "differs" and not cells[4]:
            failures.append(f"claim {cid}: differs without a reason")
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
