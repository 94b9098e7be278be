#!/usr/bin/python3
"""The replay and sweep pages of `tethersim view`, opened from the file system
in a real headless Chromium (Debian's chromium, chromium-driver and
python3-selenium): no console errors, the scene's objects, the block at the
run's final pose after the slider's end, the block's colour where the camera
puts it, and the sweep index's rows, links and sorting.

Run by ctest (label viewer) as
  /usr/bin/python3 tests/replay_browser_test.py Replay  (or Sweep, or BadInput)
with TETHERSIM_BINARY and TETHERSIM_WORK set; TETHERSIM_SCREENSHOTS names a
folder to keep the screenshots in (docs/images/replay.png comes from there).
"""
import colorsys
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from PIL import Image
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.select import Select
from selenium.webdriver.support.wait import WebDriverWait

BINARY = os.environ.get("TETHERSIM_BINARY", "build/tethersim")
WORK = os.environ.get("TETHERSIM_WORK", os.path.join(tempfile.gettempdir(), "tethersim_replay_test"))
SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHOTS = os.environ.get("TETHERSIM_SCREENSHOTS", "")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-unsafe-swiftshader", "--disable-dev-shm-usage", "--window-size=1400,900", "--hide-scrollbars"]


def tethersim(*args):
    r = subprocess.run([BINARY, *args], capture_output=True, text=True)
    return r.returncode, r.stderr


def read_json(path):
    with open(path) as f:
        return json.load(f)


def fresh(name):
    d = os.path.join(WORK, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(os.path.dirname(d), exist_ok=True)
    return d


class Browser:
    def __enter__(self):
        self.profile = tempfile.mkdtemp(prefix="tethersim_chromium_")
        opts = webdriver.ChromeOptions()
        opts.binary_location = "/usr/bin/chromium"
        for f in FLAGS + ["--user-data-dir=" + self.profile]:
            opts.add_argument(f)
        opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        self.driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
        return self.driver

    def __exit__(self, *exc):
        self.driver.quit()
        shutil.rmtree(self.profile, ignore_errors=True)


def console_errors(driver):
    return [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def open_page(driver, path, ready):
    driver.get("file://" + os.path.abspath(path))
    # The page builds itself synchronously on load; `ready` is set as its last act.
    return driver.execute_script("return window.%s ? window.%s.ready : false" % (ready, ready))


def hue_deg(rgb):
    h, _, _ = colorsys.rgb_to_hsv(*(c / 255 for c in rgb))
    return 360 * h


def region_pixels(png, x, y, half):
    im = Image.open(png).convert("RGB")
    return [im.getpixel((i, j)) for i in range(int(x) - half, int(x) + half) for j in range(int(y) - half, int(y) + half)]


def block_coloured(rgb, block_hue):
    h, s, v = colorsys.rgb_to_hsv(*(c / 255 for c in rgb))
    d = abs(360 * h - block_hue)
    return min(d, 360 - d) < 12 and s > 0.6 and v > 0.25


class Replay(unittest.TestCase):
    def test_replay_in_chromium(self):
        run = fresh("run")
        # A few seconds of the default; with TETHERSIM_SCREENSHOTS, the whole
        # run to convergence (about 25 s of wall time), for the README's image.
        length = [] if SHOTS else ["--set", "duration_s=4"]
        status, err = tethersim("run", "--quiet", *length, "--set", "output.tether_links=true", "--out", run)
        self.assertEqual(status, 0, err)
        status, err = tethersim("view", run)
        self.assertEqual(status, 0, err)
        page = os.path.join(run, "replay.html")
        self.assertTrue(os.path.exists(page))
        scene, summary = (read_json(os.path.join(run, f)) for f in ("scene.json", "summary.json"))
        with Browser() as d:
            self.assertTrue(open_page(d, page, "replay"))
            self.assertEqual(console_errors(d), [])
            n_t, n_r = len(scene["tethers"]), len(scene["robots"])
            self.assertEqual((n_t, n_r), (2, 2))
            self.assertEqual(d.execute_script("return replay.tetherObjects()"), n_t)
            self.assertEqual(d.execute_script("return replay.robotObjects()"), n_r)
            self.assertEqual(d.execute_script("return replay.wheelObjects()"), 4 * n_r)
            self.assertEqual(d.execute_script("return replay.linkSegments()"), sum(t["links"] for t in scene["tethers"]))
            self.assertEqual(d.find_element(By.ID, "notice").text, "")   # link positions present
            self.assertEqual(len(d.find_elements(By.CSS_SELECTOR, ".plot")), n_t + 1)

            # The fixed side camera at the first frame: the lower left of the
            # block's front face is block-coloured, the sky above it is not.
            d.execute_script("replay.setView('side')")
            front = d.execute_script("return replay.blockOnScreen([-0.08, -0.15, -0.12])")
            above = d.execute_script("return replay.blockOnScreen([0, -0.15, 0.45])")
            shot = os.path.join(run, "replay_side.png")
            d.save_screenshot(shot)
            block_hue = hue_deg(bytes.fromhex(d.execute_script("return replay.blockColor")[1:]))
            inside = region_pixels(shot, front["x"], front["y"], 8)
            outside = region_pixels(shot, above["x"], above["y"], 8)
            self.assertGreater(sum(block_coloured(p, block_hue) for p in inside), 0.9 * len(inside))
            self.assertEqual(sum(block_coloured(p, block_hue) for p in outside), 0)

            # The slider's end (End key, as a user would) is the run's last row.
            slider = d.find_element(By.ID, "slider")
            slider.send_keys(Keys.END)
            frames = d.execute_script("return replay.frames")
            self.assertEqual(d.execute_script("return replay.frame()"), frames - 1)
            pose = d.execute_script("return replay.blockPose()")
            fb = summary["final_block"]
            for k in ("x_m", "y_m", "z_m"):
                self.assertLess(abs(pose[k] - fb[k]), 1e-3, k)
            self.assertLess(abs(pose["angle_rad"] - fb["angle_rad"]), 1e-3)
            self.assertIn("t = %.2f" % summary["simulated_s"], d.find_element(By.ID, "time").text)
            # The step buttons move one frame and not past the end; play at
            # the end starts again from the first frame and moves on.
            d.find_element(By.ID, "fwd").click()
            self.assertEqual(d.execute_script("return replay.frame()"), frames - 1)
            d.find_element(By.ID, "back").click()
            self.assertEqual(d.execute_script("return replay.frame()"), frames - 2)
            d.find_element(By.ID, "fwd").click()
            Select(d.find_element(By.ID, "speed")).select_by_value("0.25")   # the 4 s take 16 s to play
            d.find_element(By.ID, "play").click()
            self.assertEqual(d.find_element(By.ID, "play").text, "pause")
            WebDriverWait(d, 20).until(lambda drv: 3 < drv.execute_script("return replay.frame()") < frames - 1)
            d.find_element(By.ID, "play").click()
            self.assertEqual(d.find_element(By.ID, "play").text, "play")
            self.assertEqual(console_errors(d), [])
            if SHOTS:
                os.makedirs(SHOTS, exist_ok=True)
                d.execute_script("replay.setView('report')")
                d.execute_script("const s = document.getElementById('slider'); s.value = arguments[0];"
                                 "s.dispatchEvent(new Event('input'))", int(0.75 * frames))
                d.save_screenshot(os.path.join(SHOTS, "replay.png"))

    def test_run_without_links_draws_straight_tethers_and_says_so(self):
        run = fresh("run_nolinks")
        status, err = tethersim("run", "--quiet", "--set", "duration_s=0.5", "--view", "--out", run)
        self.assertEqual(status, 0, err)
        with Browser() as d:
            self.assertTrue(open_page(d, os.path.join(run, "replay.html"), "replay"))
            self.assertEqual(console_errors(d), [])
            self.assertEqual(d.execute_script("return replay.tetherObjects()"), 2)
            self.assertEqual(d.execute_script("return replay.linkSegments()"), 2)
            self.assertIn("no link positions", d.find_element(By.ID, "notice").text)


    def test_quaternion_columns_drive_the_block_when_present(self):
        # The block is drawn with the rows' orientation quaternion, not with
        # block_angle_rad: here the quaternion is rewritten to a yaw of 0.4 rad
        # about +z on top of the recorded tilt.
        run = fresh("run_quaternion")
        status, err = tethersim("run", "--quiet", "--set", "duration_s=0.3", "--out", run)
        self.assertEqual(status, 0, err)
        path = os.path.join(run, "timeseries.csv")
        with open(path) as f:
            lines = f.read().splitlines()
        head = lines[0].split(",")
        a_col = head.index("block_angle_rad")
        q_cols = [head.index(c) for c in ("block_qw", "block_qx", "block_qy", "block_qz")]
        yaw = 0.4
        out = [lines[0]]
        for line in lines[1:]:
            cells = line.split(",")
            a = float(cells[a_col])
            # q = q_z(yaw) * q_y(a), written over the run's own quaternion
            cz, sz, cy, sy = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(a / 2), math.sin(a / 2)
            q = (cz * cy, -sz * sy, cz * sy, sz * cy)
            for c, v in zip(q_cols, q):
                cells[c] = "%.9f" % v
            out.append(",".join(cells))
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")
        self.assertEqual(tethersim("view", run)[0], 0)
        with Browser() as d:
            self.assertTrue(open_page(d, os.path.join(run, "replay.html"), "replay"))
            self.assertEqual(console_errors(d), [])
            d.find_element(By.ID, "slider").send_keys(Keys.END)
            pose = d.execute_script("return replay.blockPose()")
            for got, want in zip(pose["q_wxyz"], q):
                self.assertAlmostEqual(got, want, delta=1e-6)


    def test_shapes_are_drawn_as_they_are(self):
        # The L-shaped mesh seen from above: its two legs are block-coloured,
        # the notch between them is not (a box of its bounding size would
        # fill it). A lying cylinder seen from the side: its axis is, the
        # corner of its bounding box is not.
        source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        cases = [("l_turn_torque", "top", [[0.10, -0.08, 0.15], [-0.08, 0.10, 0.15]], [[0.15, 0.15, 0.15]]),
                 ("cylinder_roll_velocity", "side", [[0.0, -0.15, 0.0], [-0.12, -0.15, 0.0], [0.0, -0.15, 0.12]], [[-0.17, -0.15, 0.17]])]
        for name, view, on, off in cases:
            run = fresh("run_" + name)
            scenario = os.path.join(source, "scenarios", "shapes", name + ".yaml")
            status, err = tethersim("run", scenario, "--quiet", "--set", "duration_s=0.05", "--view", "--out", run)
            self.assertEqual(status, 0, err)
            with Browser() as d:
                ready = open_page(d, os.path.join(run, "replay.html"), "replay")
                self.assertEqual(console_errors(d), [], name)
                self.assertTrue(ready, name)
                d.execute_script("replay.setView('%s')" % view)
                shot = os.path.join(run, "replay_%s.png" % view)
                points = [d.execute_script("return replay.blockOnScreen(%s)" % p) for p in on + off]
                d.save_screenshot(shot)
                block_hue = hue_deg(bytes.fromhex(d.execute_script("return replay.blockColor")[1:]))
                for k, p in enumerate(points):
                    pixels = region_pixels(shot, p["x"], p["y"], 4)
                    share = sum(block_coloured(px, block_hue) for px in pixels) / len(pixels)
                    if k < len(on):
                        self.assertGreater(share, 0.9, (name, (on + off)[k]))
                    else:
                        self.assertEqual(share, 0, (name, (on + off)[k]))

    def test_winch_drums_are_drawn(self):
        # Two winches: a drum object each besides the two tethers' (links and rope).
        source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        run = fresh("run_winch")
        scenario = os.path.join(source, "scenarios", "winch", "rotate_torque.yaml")
        status, err = tethersim("run", scenario, "--quiet", "--set", "duration_s=0.05", "--set", "output.tether_links=true",
                                "--view", "--out", run)
        self.assertEqual(status, 0, err)
        with Browser() as d:
            self.assertTrue(open_page(d, os.path.join(run, "replay.html"), "replay"))
            self.assertEqual(console_errors(d), [])
            self.assertEqual(d.execute_script("return replay.drumObjects()"), 2)
            self.assertEqual(d.execute_script("return replay.tetherObjects()"), 2)


    def test_a_drum_on_a_robot_rides_with_it(self):
        # robot_reel: the robot is reeled 0.07 m toward the block; its drum follows its hitch.
        source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        run = fresh("run_winch_robot")
        scenario = os.path.join(source, "scenarios", "winch", "robot_reel.yaml")
        status, err = tethersim("run", scenario, "--quiet", "--set", "output.tether_links=true", "--view", "--out", run)
        self.assertEqual(status, 0, err)
        with open(os.path.join(run, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        with Browser() as d:
            self.assertTrue(open_page(d, os.path.join(run, "replay.html"), "replay"))
            self.assertEqual(console_errors(d), [])
            self.assertEqual(d.execute_script("return replay.drumObjects()"), 1)
            first = d.execute_script("return replay.drumAt('line')")
            self.assertEqual(first["on"], "robot:carrier")
            d.execute_script("replay.setFrame(replay.frames - 1)")
            last = d.execute_script("return replay.drumAt('line')")
            # The hitch is 0.10 m behind the chassis centre (the robot faces +x).
            self.assertAlmostEqual(last["x_m"], float(rows[-1]["carrier_x_m"]) - 0.10, delta=1e-3)
            self.assertLess(last["x_m"], first["x_m"] - 0.05)
        # Without the links, the tether is drawn straight to the drum where its robot is.
        plain = fresh("run_winch_robot_plain")
        status, err = tethersim("run", scenario, "--quiet", "--view", "--out", plain)
        self.assertEqual(status, 0, err)
        with Browser() as d:
            self.assertTrue(open_page(d, os.path.join(plain, "replay.html"), "replay"))
            self.assertEqual(console_errors(d), [])
            d.execute_script("replay.setFrame(replay.frames - 1)")
            end = d.execute_script("return replay.tetherFarEnd('line')")
            self.assertAlmostEqual(end[0], float(rows[-1]["carrier_x_m"]) - 0.10, delta=1e-3)


class Sweep(unittest.TestCase):
    def test_sweep_index_lists_sorts_and_links(self):
        d = fresh("sweep")
        os.makedirs(d)
        spec = os.path.join(d, "sweep.yaml")
        with open(spec, "w") as f:
            f.write("name: viewer_sweep\nscenario: %s/scenarios/passive.yaml\nset: [\"duration_s=0.3\"]\n"
                    "parameters:\n  - {key: block.mass_kg, values: [0.3, 0.1, 0.2]}\n" % SOURCE)
        out = os.path.join(d, "out")
        status, err = tethersim("sweep", spec, "--jobs", "2", "--out", out)
        self.assertEqual(status, 0, err)
        status, err = tethersim("view", out)
        self.assertEqual(status, 0, err)
        with Browser() as b:
            self.assertTrue(open_page(b, os.path.join(out, "index.html"), "sweepIndex"))
            self.assertEqual(console_errors(b), [])
            self.assertEqual(b.find_element(By.ID, "title").text, "viewer_sweep")
            rows = b.find_elements(By.CSS_SELECTOR, "#runs tbody tr")
            self.assertEqual(len(rows), 3)
            heads = [h.text for h in b.find_elements(By.CSS_SELECTOR, "#runs th")]
            col = heads.index("block.mass_kg")
            for h in ("converged", "max_tension_N", "status"):
                self.assertIn(h, heads)

            def column():
                return [float(r.find_elements(By.TAG_NAME, "td")[col].text)
                        for r in b.find_elements(By.CSS_SELECTOR, "#runs tbody tr")]

            self.assertEqual(column(), [0.3, 0.1, 0.2])
            b.find_elements(By.CSS_SELECTOR, "#runs th")[col].click()
            self.assertEqual(column(), [0.1, 0.2, 0.3])
            b.find_elements(By.CSS_SELECTOR, "#runs th")[col].click()
            self.assertEqual(column(), [0.3, 0.2, 0.1])
            links = [a.get_attribute("href") for a in b.find_elements(By.CSS_SELECTOR, "#runs tbody a")]
            self.assertEqual(len(links), 3)
            for href in links:
                self.assertTrue(os.path.exists(href[len("file://"):]), href)
            b.find_element(By.CSS_SELECTOR, "#runs tbody a").click()
            self.assertTrue(b.execute_script("return window.replay ? replay.ready : false"))
            self.assertEqual(console_errors(b), [])


class BadInput(unittest.TestCase):
    def test_missing_folder_and_missing_library_exit_two_with_one_line(self):
        status, err = tethersim("view", os.path.join(WORK, "no_such_run"))
        self.assertEqual(status, 2)
        self.assertIn("no such folder", err)
        self.assertEqual(err.count("\n"), 1, err)
        run = fresh("run_libs")
        self.assertEqual(tethersim("run", "--quiet", "--set", "duration_s=0.1", "--out", run)[0], 0)
        status, err = tethersim("view", run, "--js-root", os.path.join(WORK, "no_js"))
        self.assertEqual(status, 2)
        self.assertIn("three.min.js: missing; install Debian's libjs-three", err)
        self.assertEqual(err.count("\n"), 1, err)
        self.assertFalse(os.path.exists(os.path.join(run, "replay.html")))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[1:], verbosity=2)
