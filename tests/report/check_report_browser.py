#!/usr/bin/python3
"""Loads a wearplace report in a real headless Chromium (through chromium-driver and Selenium) and checks
that it renders: no console errors, every image decoded with a non-zero natural size, every SVG chart
laid out, the expected sections present. Keeps screenshots (the whole page and each section) as test
artefacts in ARTEFACT_DIR.

usage: check_report_browser.py REPORT.html ARTEFACT_DIR

Exit 0: passed; 1: a check failed; 77: Chromium, chromium-driver or Selenium is missing (ctest reports
the test as skipped, loudly; with CI=true in the environment a missing browser fails instead).
"""
import os
import shutil
import sys
import tempfile


def skip(why):
    print(f"SKIPPED: {why}", file=sys.stderr)
    sys.exit(1 if os.environ.get("CI") == "true" else 77)


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    report, artefacts = os.path.abspath(sys.argv[1]), sys.argv[2]
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
        from selenium.webdriver.common.by import By
    except ImportError:
        skip("python3-selenium is not installed (scripts/install-deps.sh --test installs it)")
    driver_path = shutil.which("chromedriver") or "/usr/bin/chromedriver"
    if not os.path.exists(driver_path):
        skip("chromium-driver is not installed (scripts/install-deps.sh --test installs it)")
    os.makedirs(artefacts, exist_ok=True)
    profile = tempfile.mkdtemp(prefix="wearplace-selenium-")
    opts = webdriver.ChromeOptions()
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--no-first-run",
              f"--user-data-dir={profile}", "--window-size=1200,1600"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    failures = []
    driver = webdriver.Chrome(service=Service(driver_path), options=opts)
    try:
        driver.get("file://" + report)
        state = driver.execute_script("return document.readyState")
        if state != "complete":
            failures.append(f"document not loaded: readyState {state}")
        for entry in driver.get_log("browser"):
            if entry.get("level") in ("SEVERE", "ERROR"):
                failures.append(f"console error: {entry.get('message')}")
        images = driver.find_elements(By.TAG_NAME, "img")
        if not images:
            failures.append("no <img> in the report (the rendered 3-D views are missing)")
        for i, img in enumerate(images):
            w = driver.execute_script("return arguments[0].naturalWidth", img)
            h = driver.execute_script("return arguments[0].naturalHeight", img)
            complete = driver.execute_script("return arguments[0].complete", img)
            if not complete or not w or not h:
                failures.append(f"image {i} ({img.get_attribute('alt')}) did not decode: natural size {w} x {h}")
        svgs = driver.find_elements(By.TAG_NAME, "svg")
        if len(svgs) < 3:
            failures.append(f"only {len(svgs)} SVG charts")
        for i, svg in enumerate(svgs):
            box = driver.execute_script("const r = arguments[0].getBoundingClientRect(); return [r.width, r.height]", svg)
            if box[0] <= 0 or box[1] <= 0:
                failures.append(f"SVG {i} has no size: {box}")
        for section in ("summary", "table2", "boxplots", "views", "heatmaps", "wear", "timeseries", "five", "measured", "inputs"):
            found = driver.find_elements(By.ID, section)
            if not found:
                failures.append(f"section #{section} is missing")
                continue
            try:
                found[0].screenshot(os.path.join(artefacts, f"section-{section}.png"))
            except Exception as e:  # a section taller than the browser can capture is not a failure
                print(f"note: no screenshot of #{section}: {e}", file=sys.stderr)
        scripts = driver.find_elements(By.TAG_NAME, "script")
        if scripts:
            failures.append(f"{len(scripts)} <script> elements: the report must need no JavaScript (escaping failed?)")
        driver.save_screenshot(os.path.join(artefacts, "report.png"))
        print(f"{len(images)} images, {len(svgs)} SVG charts; screenshots in {artefacts}")
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
