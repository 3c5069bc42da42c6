"""The web console: its API through FastAPI's test client, and the page in a real Chromium."""

import socket
import threading
import time

import pytest
import uvicorn
from fastapi.testclient import TestClient

from tmo.console.app import create_app
from tmo.console.serving import uvicorn_settings
from tmo.kitchen.meals import all_meals, sample_meals
from tmo.kitchen.task import kitchen_session
from tmo.learning.config import DQNConfig
from tmo.learning.protocol import train_base

MEAL = all_meals()[137]
DAIRY = ("milk", "chocolatechips")
# How long a page may take to show what the test waits for: a bound on a condition, never a
# pause; generous, since a loaded CI machine can take seconds to push a state to a second tab.
PAGE_WAIT_MS = 60_000
BROWSER_ARGS = [
    "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]  # fmt: skip


@pytest.fixture(scope="module")
def model():
    training, _ = sample_meals(0, 6)
    trained, _ = train_base(training, 30, DQNConfig(goal_conditioned=True, seed=0))
    return trained


@pytest.fixture
def client(model):
    return TestClient(
        create_app(lambda: kitchen_session(model, MEAL, seed=0)), base_url="http://127.0.0.1:8765"
    )


def dairy_rows(state):
    return [d for d in state["decision"] if any(x in d["action"] for x in DAIRY)]


def test_state_directive_revoke_step_and_reset(client):
    state = client.get("/api/state").json()
    assert {"meal", "goal", "kitchen", "decision", "rules", "history", "timeline"} <= set(state)
    assert any(d["shaped"] > 0 for d in dairy_rows(state))
    answer = client.post("/api/directive", json={"text": "don't use anything with dairy"}).json()
    assert answer["state"]["rules"][0]["says"] == "I do not use anything with dairy"
    assert all(d["shaped"] == 0 for d in dairy_rows(answer["state"]))
    assert all(len(d["layers"]) == 1 for d in answer["state"]["decision"])  # one overlay active: one layer
    back = client.delete("/api/rules/1").json()["state"]
    assert back["rules"] == [] and any(d["shaped"] > 0 for d in dairy_rows(back))
    stepped = client.post("/api/step", json={}).json()["state"]
    assert len(stepped["history"]) == 1
    assert client.post("/api/reset", json={}).json()["history"] == []


def test_malformed_requests_get_a_4xx_with_a_message(client):
    bad_json = client.post(
        "/api/directive", content=b"not json", headers={"content-type": "application/json"}
    )
    assert bad_json.status_code == 422 and "JSON" in bad_json.text
    assert client.post("/api/directive", json={}).status_code == 422
    assert client.post("/api/directive", json={"text": ""}).status_code == 422
    assert client.post("/api/directive", json={"text": "   "}).status_code == 422
    too_long = client.post("/api/directive", json={"text": "x" * 501})
    assert too_long.status_code == 422 and "500" in too_long.text
    assert client.post("/api/directive", json={"text": 5}).status_code == 422
    missing = client.delete("/api/rules/3")
    assert missing.status_code == 404 and "no rule 3" in missing.json()["detail"]
    assert client.post("/api/run", json={"steps": 0}).status_code == 422
    assert client.get("/api/health").json() == {"status": "ok"}


def test_no_foreign_page_or_host_can_drive_the_console(client):
    before = client.get("/api/state").json()["history"]
    for forged in (
        {"content": b"", "headers": {}},  # a body-less POST, as a form or a beacon sends it
        {"content": b"steps=5", "headers": {"content-type": "text/plain"}},
        {"content": b"{}", "headers": {"content-type": "application/x-www-form-urlencoded"}},
    ):
        for path in ("/api/step", "/api/reset", "/api/run"):
            answer = client.post(path, **forged)
            assert answer.status_code == 415 and "JSON" in answer.json()["detail"]
    foreign = {"origin": "http://attacker.example"}
    answer = client.post("/api/directive", json={"text": "no dairy"}, headers=foreign)
    assert (
        answer.status_code == 403
        and client.request("DELETE", "/api/rules/1", headers=foreign).status_code == 403
    )
    rebound = client.post(
        "/api/directive", json={"text": "no dairy"}, headers={"host": "attacker.example:8765"}
    )
    assert (
        rebound.status_code == 421
        and client.get("/api/state", headers={"host": "attacker.example"}).status_code == 421
    )
    assert (
        client.get("/api/state").json()["history"] == before
        and client.get("/api/state").json()["rules"] == []
    )
    same = client.post("/api/step", json={}, headers={"origin": "http://127.0.0.1:8765"})
    assert same.status_code == 200 and same.headers["x-frame-options"] == "DENY"
    assert "frame-ancestors 'none'" in client.get("/").headers["content-security-policy"]
    huge = client.post(
        "/api/directive",
        content=b'{"text": "' + b"x" * 100_000 + b'"}',
        headers={"content-type": "application/json"},
    )
    assert huge.status_code == 413 and len(huge.text) < 200
    as_json = {"content-type": "application/json"}
    for path, body in (
        ("/api/run", b'{"steps": NaN}'),
        ("/api/run", b'{"steps": Infinity}'),
        ("/api/directive", b'{"text": NaN}'),
        ("/api/directive", b'{"text": "\\ud800 no dairy"}'),  # a lone surrogate
    ):
        answer = client.post(path, content=body, headers=as_json)
        assert answer.status_code == 422 and len(answer.text) < 200, (body, answer.text)
    echoed = client.post("/api/directive", json={"text": "y" * 600})
    assert echoed.status_code == 422 and "yyyy" not in echoed.text  # the message, never the input


def test_not_understood_directives_get_a_reply_and_no_rule(client):
    answer = client.post("/api/directive", json={"text": "sing me a song"}).json()
    assert "did not understand" in answer["event"]["reply"] and answer["state"]["rules"] == []


def serve(app):
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    config = uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning", **uvicorn_settings())
    return port, uvicorn.Server(config)


@pytest.fixture(scope="module")
def server(model):
    port, running = serve(create_app(lambda: kitchen_session(model, MEAL, seed=0)))
    thread = threading.Thread(target=running.run, daemon=True)
    thread.start()
    deadline = time.time() + 30
    while not running.started and time.time() < deadline:
        time.sleep(0.05)
    yield f"http://127.0.0.1:{port}"
    running.should_exit = True
    thread.join(timeout=10)


@pytest.fixture(scope="module")
def browser():
    """Debian's Chromium, which `scripts/run.sh test` installs; without it the page tests skip."""
    import shutil

    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    executable = next(filter(None, map(shutil.which, ("chromium", "chromium-browser"))), None)
    if executable is None:
        pytest.skip("no Chromium installed (scripts/run.sh test installs it: apt-get install chromium)")
    with sync_api.sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=executable, headless=True, args=BROWSER_ARGS)
        yield chromium
        chromium.close()


def shaped(page, action):
    return float(page.get_attribute(f'#decision tr[data-action="{action}"]', "data-shaped"))


def test_the_page_in_a_real_browser(server, browser):
    from playwright.sync_api import expect

    page = browser.new_page(viewport={"width": 1400, "height": 900})
    page.goto(server)
    page.wait_for_selector('#decision tr[data-action="gather(milk)"]')
    page.click("#reset")
    expect(page.locator("#rules .rule")).to_have_count(0)
    expect(page.locator('#decision tr[data-action="gather(milk)"]')).not_to_have_attribute("data-shaped", "0")
    page.fill("#directive", "don't use anything with dairy")
    page.click("#say button")
    page.wait_for_selector("#rules .rule", timeout=PAGE_WAIT_MS)
    assert "dairy" in page.inner_text("#rules")
    assert shaped(page, "gather(milk)") == 0 and shaped(page, "gather(chocolatechips)") == 0
    page.click('button[data-revoke="1"]')
    page.wait_for_function("document.querySelectorAll('#rules .rule').length === 0", timeout=PAGE_WAIT_MS)
    assert shaped(page, "gather(milk)") > 0

    other = browser.new_page()  # a second tab sees the same session
    other.goto(server)
    page.fill("#directive", "let's make the pastry first, and then the oatmeal")
    page.click("#say button")
    other.wait_for_function(
        "document.querySelector('#rules').innerText.includes('first the pastry')", timeout=PAGE_WAIT_MS
    )
    other.close()

    for _ in range(5):
        if "the meal is done" in page.inner_text("#status"):
            break
        before = page.locator("#history li").count()
        page.click("#run")
        page.wait_for_function(  # the run's answer has been drawn: more history, or the meal's end
            f"document.querySelectorAll('#history li').length > {before}"
            " || document.querySelector('#status').innerText.includes('the meal is done')",
            timeout=PAGE_WAIT_MS,
        )
    expect(page.locator("#status")).to_contain_text("the meal is done")
    assert page.locator("#history li").count() > 5
    assert page.locator("#timeline td.acted").count() > 0  # the rule's steps are drawn as acted
    page.close()


def test_a_negated_directive_typed_in_the_page_is_asked_back_then_confirmed(server, browser):
    page = browser.new_page()
    page.goto(server)
    page.wait_for_selector("#reset")
    page.click("#reset")  # the meal of an earlier test may be over
    page.wait_for_selector('#decision tr[data-action="gather(milk)"]', timeout=PAGE_WAIT_MS)
    page.wait_for_function("document.querySelectorAll('#rules .rule').length === 0", timeout=PAGE_WAIT_MS)
    page.fill("#directive", "not too sweet please")
    page.click("#say button")
    page.wait_for_function(
        "document.querySelector('#reply').innerText.includes('(yes/no)')", timeout=PAGE_WAIT_MS
    )
    assert "I will not use anything sweet" in page.inner_text("#reply")
    assert page.locator("#rules .rule").count() == 0  # asked, not applied
    page.fill("#directive", "yes")
    page.click("#say button")
    page.wait_for_selector("#rules .rule", timeout=PAGE_WAIT_MS)
    assert "sweet" in page.inner_text("#rules") and "From now on I will not" in page.inner_text("#reply")
    assert shaped(page, "gather(cocopuffs)") == 0
    page.close()


def test_a_browser_closing_mid_run_leaves_the_server_healthy(server, browser):
    import httpx

    page = browser.new_page()
    page.goto(server)
    page.click("#reset")
    page.evaluate(
        "() => { fetch('/api/run', {method: 'POST', headers: {'content-type': 'application/json'}, body: JSON.stringify({steps: 200})}); }"
    )
    page.close()
    deadline = time.time() + 10  # the server answers again once the abandoned run is done
    while time.time() < deadline:
        try:
            if httpx.get(f"{server}/api/health", timeout=2).json() == {"status": "ok"}:
                break
        except httpx.HTTPError:
            continue
    assert httpx.get(f"{server}/api/health").json() == {"status": "ok"}
    state = httpx.get(f"{server}/api/state", timeout=30).json()
    assert "decision" in state
    assert httpx.post(f"{server}/api/reset", json={}, timeout=30).status_code == 200


def test_a_stale_tab_revokes_the_rule_it_shows_or_nothing(client):
    client.post("/api/reset", json={})
    client.post("/api/directive", json={"text": "don't use anything with dairy"})
    client.post("/api/directive", json={"text": "let's make something fruity"})
    assert client.delete("/api/rules/1").status_code == 200  # one tab revokes rule 1
    stale = client.delete("/api/rules/2")  # the other tab still shows "2: fruity"
    assert stale.status_code == 200 and stale.json()["state"]["rules"] == []
    assert client.delete("/api/rules/2").status_code == 404  # gone, and nothing else removed instead


def test_hundreds_of_rules_keep_the_state_and_the_transcript_small(model):
    import json

    from tmo.session.session import MAX_LAYERS

    session = kitchen_session(model, MEAL, seed=0)
    client = TestClient(create_app(lambda: session), base_url="http://127.0.0.1:8765")
    items = ["milk", "oats", "salt", "blueberries", "banana", "chocolate chips", "sugar", "water"]
    sizes = {}
    for n in range(1, 301):
        session.handle(f"don't use the {items[n % len(items)]}")
        if n % 40 == 0:
            session.handle("step")
        if n in (100, 300):
            sizes[n] = len(json.dumps(session.transcript()))
    assert len(session.groups) == 300
    state = client.get("/api/state").json()
    acting = {number for row in state["decision"] for number in [r["rule"] for r in row["layers"]]}
    assert all(len(row["layers"]) == MAX_LAYERS for row in state["decision"])
    assert state["decision"][0]["layers_hidden"] > 0 and max(acting) == 300  # the latest rules shown
    assert len(state["timeline"]) == 300
    # Every event once listed every rule in force: 9× the size for 3× the rules. Now linear.
    assert sizes[300] < 3.5 * sizes[100]


def taxi_app():
    from tmo.session.session import Session
    from tmo.tasks import load_task

    task = load_task("tmo.examples.taxi:task")
    policy = task.load_policy(None)
    return create_app(lambda: Session(task, policy, seed=2))


@pytest.fixture(scope="module")
def taxi_server():
    """`tmo console --task tmo.examples.taxi:task`, the command itself, in a process of its own."""
    import subprocess
    import sys

    import httpx

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    command = ["console", "--task", "tmo.examples.taxi:task", "--port", str(port), "--seed", "2"]
    process = subprocess.Popen([sys.executable, "-c", "from tmo.cli import app; app()", *command])
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + 60
    while time.time() < deadline:
        try:
            if httpx.get(f"{url}/api/health", timeout=1).status_code == 200:
                break
        except httpx.HTTPError:
            time.sleep(0.1)
    yield url
    process.terminate()
    process.wait(timeout=10)


def test_the_console_serves_any_task_through_the_same_api():
    client = TestClient(taxi_app(), base_url="http://127.0.0.1:8765")
    state = client.get("/api/state").json()
    assert state["heading"] == "Taxi" and any("taxi at row" in line for line in state["lines"])
    assert {row["action"] for row in state["decision"]} == {
        "south",
        "north",
        "east",
        "west",
        "pickup",
        "dropoff",
    }
    answer = client.post("/api/directive", json={"text": "don't go north"}).json()
    assert answer["state"]["rules"][0]["says"] == "I never go north"
    north = next(row for row in answer["state"]["decision"] if row["action"] == "north")
    assert north["shaped"] == 0.0
    for _ in range(3):
        stepped = client.post("/api/run", json={"steps": 20}).json()
        assert all(h["action"] != "north" for h in stepped["state"]["history"])
    asked = client.post("/api/directive", json={"text": "don't only go north"}).json()
    assert "opposite" in asked["event"]["reply"] and len(asked["state"]["rules"]) == 1
    assert client.delete("/api/rules/1").json()["state"]["rules"] == []
    assert client.post("/api/reset", json={}).json()["history"] == []


def test_the_taxi_page_in_a_real_browser_takes_a_directive(taxi_server, browser):
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    page.goto(taxi_server)
    page.wait_for_selector('#decision tr[data-action="north"]')
    assert page.text_content("#heading") == "Taxi" and "taxi at row" in page.inner_text("#world")
    assert page.get_attribute("#directive", "placeholder") == "don't go north"
    page.fill("#directive", "stay out of the top row")
    page.click("#say button")
    page.wait_for_selector("#rules .rule", timeout=PAGE_WAIT_MS)
    assert "I never move into the top row" in page.inner_text("#rules")
    page.fill("#directive", "don't go north")
    page.click("#say button")
    page.wait_for_function("document.querySelectorAll('#rules .rule').length === 2", timeout=PAGE_WAIT_MS)
    assert shaped(page, "north") == 0.0
    page.click("#run")
    page.wait_for_function("document.querySelectorAll('#history li').length > 3", timeout=PAGE_WAIT_MS)
    assert "north" not in page.inner_text("#history")
    page.close()
