"""The playground in headless Chromium (selenium + Debian's chromium-driver) against a real
``pgagen serve``: typing a kernel shows its counts and code, errors point at their column,
shareable URLs open with their results, the conventions view, laptop and phone widths."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the serve extra is not installed: pip install -e '.[test]'")
pytest.importorskip("selenium", reason="selenium is not installed: pip install -e '.[test]'")

from selenium import webdriver  # noqa: E402
from selenium.common.exceptions import WebDriverException  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import Select, WebDriverWait  # noqa: E402

from pgagen.serve import launch  # noqa: E402

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver") or (
    "/usr/bin/chromedriver" if Path("/usr/bin/chromedriver").exists() else None)
pytestmark = pytest.mark.skipif(
    CHROMIUM is None or CHROMEDRIVER is None,
    reason="needs chromium and chromedriver (apt-get install chromium chromium-driver; "
           ".ci/install does)")
WAIT = 90          # generous: the machine may be busy


@pytest.fixture(scope="module")
def server():
    proc, base = launch.start("--workers", "2")
    yield base
    launch.stop(proc)


@pytest.fixture(scope="module")
def driver():
    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
              "--window-size=1400,1000"):
        opts.add_argument(a)
    opts.binary_location = CHROMIUM
    try:
        drv = webdriver.Chrome(service=webdriver.ChromeService(CHROMEDRIVER), options=opts)
    except WebDriverException as err:
        pytest.fail(f"chromium did not start under chromedriver: {err.msg}")
    drv.set_page_load_timeout(WAIT)
    yield drv
    drv.quit()


def wait_for(drv, cond, what: str):
    return WebDriverWait(drv, WAIT, poll_frequency=0.1).until(
        lambda d: cond(d), message=f"waited {WAIT} s for {what}")


def state(drv) -> str:
    return drv.find_element(By.TAG_NAME, "body").get_attribute("data-state")


def text(drv, css: str) -> str:
    found = drv.find_elements(By.CSS_SELECTOR, css)
    return found[0].text if found else ""


def set_input(drv, name: str, kind: str, assume: str) -> None:
    wait_for(drv, lambda d: d.find_elements(By.CSS_SELECTOR, f'select.kind[data-name="{name}"]'),
             f"the input row of {name}")
    Select(drv.find_element(By.CSS_SELECTOR, f'select.kind[data-name="{name}"]')) \
        .select_by_value(kind)
    Select(drv.find_element(By.CSS_SELECTOR, f'select.assume[data-name="{name}"]')) \
        .select_by_value(assume)


def type_expr(drv, expr: str) -> None:
    box = drv.find_element(By.ID, "expr")
    box.clear()
    box.send_keys(expr)


def test_typing_a_kernel_shows_counts_code_and_verification(server, driver, tmp_path):
    driver.get(server + "/?expr=a%20%5E%20b&dim=3&in=a:plane&in=b:plane")
    wait_for(driver, lambda d: state(d) == "ok", "the first result")
    assert "21 mul" not in text(driver, "#counts")
    type_expr(driver, "M >> P")
    set_input(driver, "M", "motor", "normalized")
    set_input(driver, "P", "point", "unit")
    wait_for(driver, lambda d: "21 mul" in text(d, "#counts") and state(d) == "ok",
             "21 mul in the counts")
    assert "18 add" in text(driver, ".headline")
    c_code = text(driver, 'article.panel[data-lang="c"] pre')
    assert re.search(r"\bpga3d_kernel\(\s*(const\s+)?pga3d_\w+\s+M,", c_code), c_code[:2000]
    langs = [e.get_attribute("data-lang")
             for e in driver.find_elements(By.CSS_SELECTOR, "article.panel")]
    assert {"c", "cpp", "rust", "glsl", "python"} <= set(langs)
    assert "pga3d.hpp" in text(driver, 'article.panel[data-lang="cpp"] h3')
    # highlighted by the server: Pygments' classes in the code
    assert driver.find_elements(By.CSS_SELECTOR, 'article.panel[data-lang="c"] pre span.k')
    assert "e021 = " in text(driver, "#program")
    wait_for(driver, lambda d: "passed, 0 failed" in text(d, "#verify-result"),
             "the verification result")
    # the URL is the shareable form of what is on screen
    search = driver.execute_script("return location.search")
    assert search.startswith("?expr=M%20%3E%3E%20P&dim=3&in=M%3Amotor&in=P%3Apoint")
    assert "assume=M%3Anormalized" in search and "assume=P%3Aunit" in search
    # "Download the library": the page's one-kernel spec through /v1/build (same engine);
    # the anchor's click is caught to see the file it would save
    driver.execute_script("""window.__saved = [];
        HTMLAnchorElement.prototype.click = function () {
          fetch(this.href).then((r) => r.blob())
            .then((b) => window.__saved.push([this.download, b.size])); };""")
    driver.find_element(By.ID, "download-zip").click()
    saved = wait_for(driver, lambda d: d.execute_script("return window.__saved")[:1],
                     "the library zip")
    assert saved[0][0] == "pga3d.zip" and saved[0][1] > 1000
    shot = tmp_path / "playground.png"
    assert driver.save_screenshot(str(shot))
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 20_000


def test_bad_expression_shows_its_error_at_the_column(server, driver):
    driver.get(server + "/?expr=M%20%3E%3E%20P&dim=3&in=M:motor&in=P:point")
    wait_for(driver, lambda d: state(d) == "ok", "the first result")
    type_expr(driver, "M >> (P")
    wait_for(driver, lambda d: state(d) == "error", "the error")
    err = driver.find_element(By.ID, "expr-error")
    assert err.is_displayed()
    caret, message = err.get_attribute("textContent").split("\n", 1)
    assert caret == " " * 5 + "^"                   # under the '(' at column 6
    assert message == "syntax error: '(' was never closed (at column 6)"
    assert driver.find_element(By.ID, "expr").get_attribute("aria-invalid") == "true"
    type_expr(driver, "M >> P")                     # fixed: the error goes away
    wait_for(driver, lambda d: state(d) == "ok", "the corrected result")
    assert not driver.find_element(By.ID, "expr-error").is_displayed()


def test_shareable_url_opens_with_its_results(server, driver):
    driver.get(server + "/?expr=M%20%3E%3E%20P&dim=3&in=M:motor&in=P:point"
                        "&assume=M:normalized&assume=P:unit&lang=c,python&batch=1")
    wait_for(driver, lambda d: state(d) == "ok" and "21 mul" in text(d, "#counts"),
             "the shared request's results")
    assert driver.find_element(By.ID, "expr").get_attribute("value") == "M >> P"
    assert Select(driver.find_element(By.CSS_SELECTOR, 'select.assume[data-name="M"]')) \
        .first_selected_option.get_attribute("value") == "normalized"
    langs = {e.get_attribute("data-lang")
             for e in driver.find_elements(By.CSS_SELECTOR, "article.panel")}
    assert langs == {"c", "cpp", "python"}          # the C++ header comes with the C one
    assert "per_element" in text(driver, "#ops-table")  # batch=1: setup / per element rows
    assert "pga3d_kernel_batch" in text(driver, 'article.panel[data-lang="c"] pre')
    # batch=NAMES: the per-element inputs, kept in the shareable URL
    driver.get(server + "/?expr=M%20%3E%3E%20P&dim=3&in=M:motor&in=P:point"
                        "&assume=M:normalized&assume=P:unit&batch=P")
    wait_for(driver, lambda d: state(d) == "ok" and "per_element" in text(d, "#ops-table"),
             "the batch split with named per-element inputs")
    assert driver.execute_script("return location.search").endswith("&batch=P")
    driver.get(server + "/?expr=M%20%3E%3E%20P&dim=3&in=M:motor&in=P:point"
                        "&profile=lexicographic&lang=rust&scalar=float")
    wait_for(driver, lambda d: state(d) == "ok" and d.find_elements(
        By.CSS_SELECTOR, 'article.panel[data-lang="rust"]'), "the lexicographic Rust kernel")
    rust = text(driver, 'article.panel[data-lang="rust"] pre')
    assert "profile lexicographic" in rust and "f32" in rust and "e023" in rust
    assert Select(driver.find_element(By.ID, "profile")).first_selected_option.text \
        == "lexicographic"


def test_conventions_view(server, driver):
    driver.get(server + "/?view=conventions")
    wait_for(driver, lambda d: "Sign differences" in text(d, "#cv-signs"), "the comparison")
    Select(driver.find_element(By.ID, "cv-to")).select_by_value("lexicographic")
    wait_for(driver, lambda d: "lexicographic relative to" in text(d, "#cv-status"),
             "the lexicographic comparison")
    wait_for(driver, lambda d: "e032 → -e023" in text(d, "#cv-compare"), "the coefficient map")
    driver.find_element(By.ID, "cv-checks").click()
    wait_for(driver, lambda d: "Identity checks" in text(d, "#cv-report"), "the checks")
    assert not driver.find_elements(By.CSS_SELECTOR, "#cv-report td.fail")


@pytest.mark.parametrize("width, height", [(1366, 768), (390, 844)])
def test_fits_laptop_and_phone_widths(server, driver, tmp_path, width, height):
    driver.set_window_size(width, height)
    try:
        driver.get(server + "/?expr=M%20%3E%3E%20L&dim=3&in=M:motor&in=L:line"
                            "&assume=M:normalized")
        wait_for(driver, lambda d: state(d) == "ok", "the result")
        inner = driver.execute_script("return window.innerWidth")
        scroll = driver.execute_script("return document.documentElement.scrollWidth")
        assert scroll <= inner + 1, "the page scrolls sideways"
        box = driver.find_element(By.ID, "expr").rect
        assert box["x"] >= 0 and box["x"] + box["width"] <= inner
        assert driver.save_screenshot(str(tmp_path / f"playground-{width}.png"))
    finally:
        driver.set_window_size(1400, 1000)


def test_api_reference_page(server, driver):
    driver.get(server + "/v1/docs")
    wait_for(driver, lambda d: state(d) == "ok", "the API reference")
    heads = [e.text for e in driver.find_elements(By.CSS_SELECTOR, "section.endpoint h2")]
    for h in ("POST /v1/count", "POST /v1/gen", "POST /v1/build", "GET /v1/table",
              "GET /v1/conventions/compare", "GET /v1/health"):
        assert h in heads
    assert "timeout" in text(driver, 'section[id="post-/v1/gen"]')
