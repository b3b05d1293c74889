#!/usr/bin/python3
"""Opens DIR/report.html in headless Chromium (Debian package chromium), checks that the
page logs no console message (the report has no script, so any message is an error such
as a resource that failed to load), takes a screenshot and checks it is not blank.

A control page with a deliberate console.error and a missing image is opened first: if
its messages are not seen, the console check itself is broken and the test fails.
Exits 77 (CTest: skipped) with a clear message only if chromium is not installed and the
environment variable CI is not set; in CI a missing chromium fails.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "figures"))
from png_check import luma_statistics  # noqa: E402

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--hide-scrollbars", "--enable-logging=stderr", "--v=0"]


def chromium():
    for name in ("chromium", "chromium-browser"):
        p = shutil.which(name)
        if p:
            return p
    return None


def open_page(exe, url, shot, size="1280,2600"):
    with tempfile.TemporaryDirectory() as profile:
        cmd = [exe] + FLAGS + [f"--user-data-dir={profile}", f"--window-size={size}", f"--screenshot={shot}", url]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
    console = [l for l in p.stderr.splitlines() if "CONSOLE" in l]
    return p, console


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True)
    ap.add_argument("--workdir", required=True)
    a = ap.parse_args()
    exe = chromium()
    if exe is None:
        why = "chromium is not installed (Debian package chromium; bash scripts/install-deps.sh installs it)"
        # in CI a missing browser is a broken environment, not a reason to pass
        if os.environ.get("CI"):
            sys.exit("FAIL: " + why + "; CI is set, so this check may not be skipped")
        print("SKIP: " + why)
        sys.exit(77)
    os.makedirs(a.workdir, exist_ok=True)
    failures = []
    # control: the console check must see a deliberate error
    control = os.path.join(a.workdir, "control.html")
    with open(control, "w") as f:
        f.write('<!DOCTYPE html><html><body><p>control</p><script>console.error("wheelset-control-error")</script>'
                '<img src="no-such-image.png"></body></html>')
    p, console = open_page(exe, "file://" + os.path.abspath(control), os.path.join(a.workdir, "control.png"), "400,300")
    if not any("wheelset-control-error" in l for l in console):
        sys.exit("FAIL: the console check does not work: the control page's console.error was not seen\n"
                 f"exit {p.returncode}\n{p.stderr[-3000:]}")
    report = os.path.abspath(os.path.join(a.dir, "report.html"))
    shot = os.path.join(a.workdir, "report.png")
    if os.path.exists(shot):
        os.remove(shot)
    p, console = open_page(exe, "file://" + report, shot)
    if p.returncode != 0:
        failures.append(f"chromium exited {p.returncode}")
    for l in console:
        failures.append("console: " + l.strip())
    if not os.path.isfile(shot):
        failures.append("no screenshot was written")
    else:
        w, h, var, ink = luma_statistics(shot, step=4)
        print(f"  screenshot {shot}: {w}x{h}, luma variance {var:.1f}, ink {ink:.3f}")
        # a white page has variance 0; text, tables and the first figures give hundreds
        if var < 60.0 or ink < 0.003:
            failures.append(f"screenshot is blank (variance {var:.1f}, ink {ink:.4f})")
    if failures:
        sys.exit("FAIL:\n  " + "\n  ".join(failures))
    print("OK: the report opens in headless chromium with no console message; screenshot not blank")


if __name__ == "__main__":
    main()
