"""The console as a window on any task (#27): the state pushed to every open page (server-sent
events) instead of polled, the env's own picture where it draws one, text grids kept as grids,
the history numbered once."""

import json
import threading
import time

import gymnasium
import httpx
import numpy as np
import pytest
from fastapi.testclient import TestClient

from test_console import BROWSER_ARGS, browser, serve  # noqa: F401 - the module's browser
from tmo.console.app import create_app, png
from tmo.session.session import Session
from tmo.tasks import load_task


class Painted(gymnasium.Wrapper):
    """Taxi, drawing a picture of its own: a square that is red while the taxi is in the top row."""

    render_mode = "rgb_array"

    def render(self):
        row = self.env.unwrapped.decode(self.env.unwrapped.s)[0]
        frame = np.zeros((20, 30, 3), dtype=np.uint8)
        frame[:, :, 0 if row == 0 else 2] = 200
        return frame


def taxi(painted=False):
    import dataclasses

    task = load_task("tmo.examples.taxi:task")
    if painted:
        task = dataclasses.replace(task, make_env=lambda: Painted(gymnasium.make("Taxi-v4")))
    return task


@pytest.fixture()
def live():
    task = taxi()
    policy = task.load_policy(None)
    port, running = serve(create_app(lambda: Session(task, policy, seed=2)))
    thread = threading.Thread(target=running.run, daemon=True)
    thread.start()
    deadline = time.time() + 30
    while not running.started and time.time() < deadline:
        time.sleep(0.05)
    yield f"http://127.0.0.1:{port}"
    running.should_exit = True
    thread.join(timeout=10)


def events(response):
    """The data of each server-sent event, as it comes."""
    for line in response.iter_lines():
        if line.startswith("data: "):
            yield json.loads(line[6:])


def test_every_open_view_hears_a_change_made_anywhere(live):
    with httpx.Client(base_url=live, timeout=30) as client, client.stream("GET", "/api/stream") as stream:
        assert stream.headers["content-type"].startswith("text/event-stream")
        seen = events(stream)
        first = next(seen)
        assert first["rules"] == [] and "taxi at row" in "\n".join(first["lines"])
        answer = client.post("/api/directive", json={"text": "don't go north"})  # as from another tab
        assert answer.status_code == 200
        pushed = next(seen)
        assert [r["says"] for r in pushed["rules"]] == ["I never go north"]
        client.post("/api/step", json={})
        assert next(seen)["steps"] == 1


def test_the_envs_own_picture_is_served_where_it_draws_one():
    task = taxi(painted=True)
    client = TestClient(
        create_app(lambda: Session(task, task.load_policy(None), seed=2)), base_url="http://127.0.0.1:8765"
    )
    state = client.get("/api/state").json()
    assert state["picture"] is True
    picture = client.get("/api/picture.png")
    assert picture.status_code == 200 and picture.content[:8] == b"\x89PNG\r\n\x1a\n"
    plain = TestClient(
        create_app(lambda: Session(taxi(), taxi().load_policy(None), seed=2)),
        base_url="http://127.0.0.1:8765",
    )
    assert plain.get("/api/state").json()["picture"] is False
    refused = plain.get("/api/picture.png")
    assert refused.status_code == 404 and "rgb_array" in refused.json()["detail"]
    with pytest.raises(Exception, match="not an RGB image"):
        png(np.zeros((4, 4)))


def test_the_page_keeps_a_grid_a_grid_numbers_history_once_and_lives(live, browser):  # noqa: F811
    page = browser.new_page()
    page.goto(live)
    page.wait_for_function(
        "document.querySelector('#world').innerText.includes('taxi at row')", timeout=20000
    )
    world = page.inner_text("#world")
    assert "\n" in world and page.locator("#world li").count() == 0  # one block of text, not bullets
    assert page.evaluate("getComputedStyle(document.querySelector('#world')).whiteSpace") == "pre-wrap"
    httpx.post(f"{live}/api/directive", json={"text": "don't go south"}, timeout=30)  # from elsewhere
    page.wait_for_function(
        "document.querySelector('#rules').innerText.includes('I never go south')", timeout=20000
    )
    for _ in range(3):
        httpx.post(f"{live}/api/step", json={}, timeout=30)
    page.wait_for_function("document.querySelectorAll('#history li').length === 3", timeout=20000)
    first = page.locator("#history li").first
    assert first.get_attribute("value") == "1" and not first.inner_text().startswith("1.")
    page.close()
