"""The web player in a real browser: Debian's headless Chromium (WebGL through SwiftShader)
driven by Selenium and chromium-driver, the page opened from file:// as a user would.

Skipped, with the reason, only where Chromium, chromium-driver or the selenium package is
not installed (``scripts/system-deps.sh`` installs ``chromium chromium-driver`` from Debian,
``pip install -e '.[test]'`` installs selenium); CI installs both, so there they run.
"""

from __future__ import annotations

import base64
import io
import json
import shutil
import time

import numpy as np
import pytest

pytestmark = pytest.mark.slow

WIDTH, HEIGHT = 640, 360


def _chromium() -> tuple[str, str]:
    try:
        import selenium  # noqa: F401
    except ImportError:
        pytest.skip("selenium is not installed (pip install -e '.[test]')")
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    driver = shutil.which("chromedriver")
    if browser is None or driver is None:
        pytest.skip("Chromium or chromium-driver is not installed (scripts/system-deps.sh "
                    "installs Debian's chromium and chromium-driver)")
    return browser, driver


@pytest.fixture(scope="module")
def pipe():
    from signtrans.pipeline import Pipeline

    with Pipeline() as p:
        yield p


@pytest.fixture(scope="module")
def page(pipe, tmp_path_factory):
    """The player of "Jedu do Jihlavy", open in headless Chromium: (driver, timeline, folder)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    from signtrans.output.gltf import export_gltf
    from signtrans.pipeline import RenderSettings
    from signtrans.player import write_player

    browser, driver_exe = _chromium()
    timeline = pipe.timeline(pipe.plan("Jedu do Jihlavy"))
    work = tmp_path_factory.mktemp("browser")
    # the camera that `signtrans "…" -o jedu.glb` gives it: the render's, fitted to the signing
    export_gltf(timeline, pipe.model, work / "jedu.glb", aspect=WIDTH / HEIGHT,
                camera=pipe.camera(RenderSettings(width=WIDTH, height=HEIGHT), timeline))
    folder = work / "player"
    write_player(work / "jedu.glb", folder)

    opts = webdriver.ChromeOptions()
    opts.binary_location = browser
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                "--force-device-scale-factor=1", "--window-size=900,1000",
                "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync"):
        opts.add_argument(arg)
    opts.set_capability("goog:loggingPrefs", {"performance": "ALL", "browser": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_exe), options=opts)
    try:
        driver.set_script_timeout(120)
        driver.get((folder / "index.html").as_uri())
        status = driver.execute_async_script(
            "const done = arguments[0];"
            "window.signtransPlayer.ready.then(() => done('ready'), e => done('error: ' + e));")
        assert status == "ready", status
        # a 640×360 view, the size the offline render is made at
        driver.execute_script(
            "document.querySelector('main').style.maxWidth = 'none';"
            f"document.querySelector('.stage').style.width = '{WIDTH}px';")
        yield driver, timeline, folder
    finally:
        driver.quit()


def _wait(driver, condition_js: str, timeout: float = 60.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = driver.execute_script("return " + condition_js)
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {condition_js}")


def _png(data_url: str) -> np.ndarray:
    from PIL import Image

    raw = base64.b64decode(data_url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(raw)).convert("RGB"))


def _skin(img: np.ndarray) -> np.ndarray:
    """Skin-coloured pixels: warm (red well above blue) and not dark. The background (a cool
    grey), the top (near black) and the trousers are none of these. The thresholds are loose
    so that the silhouette, not the two renderers' shading, decides."""
    rgb = img.astype(np.int32)
    return (rgb[..., 0] - rgb[..., 2] > 30) & (rgb[..., 0] > 80)


def _hand_box(pipe, timeline, t: float, camera, hand: str = "P", margin: int = 24):
    from signtrans.character.kinematics import joint_positions

    skeleton = pipe.model.skeleton
    joints = joint_positions(skeleton, timeline.pose_at(t))
    fingers = ("Palec", "UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")
    bones = [i for i, n in enumerate(skeleton.names)
             if n == hand + "Zapesti" or (n.startswith(hand) and n[1:].startswith(fingers))]
    px, _ = camera.project(joints[bones], WIDTH, HEIGHT)
    x0, y0 = np.floor(px.min(axis=0)).astype(int) - margin
    x1, y1 = np.ceil(px.max(axis=0)).astype(int) + margin
    return max(x0, 0), max(y0, 0), min(x1, WIDTH), min(y1, HEIGHT)


def _iou(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.sum(a & b)) / max(1, int(np.sum(a | b)))


@pytest.mark.gl
def test_screenshot_mid_sign_matches_the_offline_render(pipe, page, tmp_path):
    from PIL import Image

    from signtrans.errors import RenderError
    from signtrans.pipeline import RenderSettings

    driver, timeline, _ = page
    sign = next(g for g in timeline.glosses if g.kind != "pause")
    mid = (sign.start + sign.end) / 2
    # play for real up to shortly before the middle of the first sign, then stop exactly there
    driver.execute_script("window.signtransPlayer.seek(0); window.signtransPlayer.play();")
    _wait(driver, f"window.signtransPlayer.time >= {mid - 0.2}")
    driver.execute_script(f"window.signtransPlayer.pause(); window.signtransPlayer.seek({mid});")
    shot = _png(driver.execute_script("return window.signtransPlayer.snapshot();"))
    assert shot.shape == (HEIGHT, WIDTH, 3)

    still = tmp_path / "offline.png"
    try:
        pipe.render_still(timeline, mid, still, RenderSettings(width=WIDTH, height=HEIGHT))
    except RenderError as exc:
        pytest.skip(f"no OpenGL context for the offline render: {exc}")
    offline = np.asarray(Image.open(still).convert("RGB"))
    Image.fromarray(shot).save(tmp_path / "browser.png")  # for a look when it fails

    camera = pipe.camera(RenderSettings(width=WIDTH, height=HEIGHT), timeline)
    x0, y0, x1, y1 = _hand_box(pipe, timeline, mid, camera)
    a, b = _skin(shot)[y0:y1, x0:x1], _skin(offline)[y0:y1, x0:x1]
    assert b.sum() > 300, "the hand is not in view in the offline render"
    iou = _iou(a, b)
    print(f"hand silhouette IoU {iou:.3f}")
    assert iou >= 0.9, f"hand silhouette IoU {iou:.3f} (box {x0},{y0}-{x1},{y1}); see {tmp_path}"
    # the whole figure too: everything that is not background
    bg = np.array([0xD9, 0xDD, 0xE3])
    fig_a = np.abs(shot.astype(int) - bg).sum(axis=-1) > 30
    fig_b = np.abs(offline.astype(int) - bg).sum(axis=-1) > 30
    assert _iou(fig_a, fig_b) >= 0.95


def test_clicking_a_gloss_replays_that_sign_and_stops_at_its_end(page):
    driver, timeline, _ = page
    from selenium.webdriver.common.by import By

    glosses = [g for g in timeline.glosses if g.kind != "pause"]
    assert len(glosses) >= 2
    target = glosses[1]
    driver.execute_script("window.signtransPlayer.pause(); window.signtransPlayer.seek(0);")
    buttons = driver.find_elements(By.CSS_SELECTOR, "#glosses button")
    assert [b.text for b in buttons] == [g.text for g in glosses]
    assert buttons[1].get_attribute("aria-label").startswith(f"Replay the sign {target.text}")
    buttons[1].click()
    t = driver.execute_script("return window.signtransPlayer.time")
    assert target.start - 1e-3 <= t < target.end
    assert driver.execute_script("return window.signtransPlayer.playing")
    _wait(driver, "document.querySelectorAll('#glosses button')[1]"
                  ".getAttribute('aria-current') === 'true'")
    _wait(driver, "!window.signtransPlayer.playing", timeout=90)
    t = driver.execute_script("return window.signtransPlayer.time")
    assert t == pytest.approx(target.end, abs=1e-3)


def test_keyboard_and_labelled_controls(page):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    driver, timeline, _ = page
    driver.execute_script("window.signtransPlayer.pause(); window.signtransPlayer.seek(0.5);")
    body = driver.find_element(By.TAG_NAME, "body")
    play = driver.find_element(By.ID, "play")
    assert play.get_attribute("aria-label") == "Play"
    body.send_keys("k")
    assert driver.execute_script("return window.signtransPlayer.playing")
    assert play.get_attribute("aria-label") == "Pause" and play.get_attribute("aria-pressed") == "true"
    body.send_keys("k")
    assert not driver.execute_script("return window.signtransPlayer.playing")
    before = driver.execute_script("return window.signtransPlayer.time")
    body.send_keys("l")
    assert driver.execute_script("return window.signtransPlayer.time") == pytest.approx(
        min(before + 1, timeline.duration), abs=1e-6)
    speed = driver.find_element(By.ID, "speed")
    speed.send_keys(Keys.ARROW_RIGHT)
    assert driver.execute_script("return window.signtransPlayer.speed") == 1.25
    speed.send_keys(Keys.END)
    assert driver.execute_script("return window.signtransPlayer.speed") == 1.5
    body.send_keys("[")
    assert driver.execute_script("return window.signtransPlayer.speed") == 1.25
    # every control has an accessible name
    for el in driver.find_elements(By.CSS_SELECTOR, "button, input"):
        name = el.get_attribute("aria-label") or driver.execute_script(
            "const l = document.querySelector(`label[for='${arguments[0].id}']`);"
            "return l ? l.textContent : arguments[0].textContent;", el)
        assert name and name.strip(), el.get_attribute("id")
    # the camera orbits from the keyboard
    view = driver.find_element(By.ID, "view")
    eye = driver.execute_script("return window.signtransPlayer.cameraPosition()")
    view.send_keys(Keys.ARROW_LEFT)
    moved = driver.execute_script("return window.signtransPlayer.cameraPosition()")
    assert np.linalg.norm(np.subtract(eye, moved)) > 0.05
    driver.find_element(By.ID, "reset-view").click()
    back = driver.execute_script("return window.signtransPlayer.cameraPosition()")
    assert np.allclose(back, eye, atol=1e-6)


def test_no_network_request_and_no_error_in_the_browser_log(page):
    driver, _, folder = page
    urls = []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    assert urls, "the performance log recorded no request at all"
    outside = [u for u in urls if not (u.startswith(folder.as_uri() + "/")
                                       or u.startswith(("data:", "blob:")))]
    assert outside == []
    severe = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert severe == []
