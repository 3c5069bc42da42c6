"""Rules that persist: an overlay stack to and from a readable JSON file.

    {"format": "tmo-rules/1", "domain": "Taxi-v4", "n_actions": 6,
     "tau": 0.0, "transfer_mode": "move", "conflicts": "drop-newest",
     "rules": [{"number": 1, "kind": "prohibit", "rule": "north(a)", "says": "I never go north"}]}

The rules are kept in the order they were added, with their numbers (the stack's ids) and, for
a transfer, its own transfer mode. Loading checks the file against the domain it is loaded into
— its name and its number of actions — and compiles every rule there, so a file written for
another domain, or a rule naming a predicate the domain lacks, is refused with the line's
number and nothing is half-loaded. The text of a rule is parsed by the rule grammar, never
evaluated.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from tmo.errors import TmoError
from tmo.logic.printer import format_rule
from tmo.overlays.kinds import OverlayKind
from tmo.overlays.stack import OverlayStack

FORMAT = "tmo-rules/1"


class RulesFileError(TmoError, ValueError):
    """A rules file that cannot be read into this domain."""


def rules_of(
    stack: OverlayStack, says: Mapping[int, str] | None = None, groups: Mapping[int, int] | None = None
) -> dict[str, Any]:
    """The stack as the file holds it; `says` gives a rule's reading, by number, if it has one;
    `groups` the number of the directive it came with, where several rules came with one
    (a session numbers "no dairy, and something fruity" as one rule of two overlays)."""
    rules = []
    for entry in stack.entries:
        overlay = entry.overlay
        item: dict[str, Any] = {
            "number": entry.id,
            "kind": overlay.kind.value,
            "rule": format_rule(overlay.rule),
        }
        if overlay.kind is OverlayKind.TRANSFER and overlay.mode is not stack.transfer_mode:
            item["transfer_mode"] = overlay.mode.value
        if says and entry.id in says:
            item["says"] = says[entry.id]
        if groups and entry.id in groups:
            item["group"] = groups[entry.id]
        rules.append(item)
    return {
        "format": FORMAT,
        "domain": stack.domain.name,
        "n_actions": stack.domain.n_actions,
        "tau": stack.tau,
        "transfer_mode": stack.transfer_mode.value,
        "conflicts": stack.conflicts.value,
        "rules": rules,
    }


def save_rules(
    stack: OverlayStack,
    path: str | Path,
    says: Mapping[int, str] | None = None,
    groups: Mapping[int, int] | None = None,
) -> Path:
    """Write the stack's rules to `path` (JSON, UTF-8), atomically: a crash leaves the old file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    text = json.dumps(rules_of(stack, says, groups), indent=2, ensure_ascii=False) + "\n"
    partial.write_text(text, encoding="utf-8")
    partial.replace(path)
    return path


def read_rules(path: str | Path) -> dict[str, Any]:
    """The file's contents, checked for form (not yet against a domain)."""
    path = Path(path)
    try:
        data = json.loads(path.read_bytes().decode("utf-8"))
    except FileNotFoundError:
        raise RulesFileError(f"no rules file {path}") from None
    except UnicodeDecodeError:
        raise RulesFileError(f"{path} is not UTF-8 text") from None
    except json.JSONDecodeError as error:
        raise RulesFileError(f"{path} is not JSON ({error.msg}, line {error.lineno})") from None
    return checked_rules(data, path)


def checked_rules(data: Any, path: str | Path) -> dict[str, Any]:
    """Rules as a file holds them (parsed JSON), checked for form; `path` names them in errors."""
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise RulesFileError(f"{path} is not a rules file (its format should be {FORMAT!r})")
    for field, kind in (("domain", str), ("n_actions", int), ("rules", list)):
        if not isinstance(data.get(field), kind) or isinstance(data.get(field), bool):
            raise RulesFileError(f"{path}: {field!r} is {data.get(field)!r}")
    numbers = set()
    for place, item in enumerate(data["rules"], 1):
        where = f"{path}: rule {place}"
        if not isinstance(item, dict):
            raise RulesFileError(f"{where} is not an object")
        number = item.get("number")
        if not isinstance(number, int) or isinstance(number, bool) or number < 1 or number in numbers:
            raise RulesFileError(f"{where}: its number {number!r} is not a new positive whole number")
        numbers.add(number)
        if item.get("kind") not in ("permit", "prohibit", "transfer") or not isinstance(
            item.get("rule"), str
        ):
            raise RulesFileError(f"{where}: needs a kind (permit, prohibit or transfer) and a rule")
        if "says" in item and not isinstance(item["says"], str):
            raise RulesFileError(f"{where}: 'says' is not text")
        group = item.get("group", number)
        if not isinstance(group, int) or isinstance(group, bool) or group < 1:
            raise RulesFileError(f"{where}: its group {group!r} is not a positive whole number")
    return data


def load_rules(
    path: str | Path, domain: Any, backend: str | Any = "compiled", **stack_options: Any
) -> tuple[OverlayStack, dict[int, str]]:
    """A new stack over `domain` with the file's rules, in order and with their numbers; and each
    rule's reading, by number, where the file gives one. `stack_options` (tau, transfer_mode,
    conflicts) override the file's."""
    data = read_rules(path)
    check_domain(data, domain, path)
    options = {"tau": data.get("tau", 0.0), "transfer_mode": data.get("transfer_mode", "move")}
    options["conflicts"] = data.get("conflicts", "drop-newest")
    options.update(stack_options)
    try:
        stack = OverlayStack(domain, backend=backend, **options)
    except (TmoError, ValueError) as error:
        raise RulesFileError(f"{path}: {error}") from None
    says = {}
    for place, item in enumerate(sorted(data["rules"], key=lambda r: r["number"]), 1):
        stack._next_id = item["number"]  # the numbers persist: "forget rule 3" means the same rule
        try:
            stack.add(item["kind"], item["rule"], item.get("transfer_mode"))
        except TmoError as error:
            raise RulesFileError(f"{path}: rule {place} ({item['rule']!r}): {error}") from None
        if "says" in item:
            says[item["number"]] = item["says"]
    return stack, says


def check_domain(data: Mapping[str, Any], domain: Any, path: str | Path) -> None:
    if data["domain"] != domain.name or data["n_actions"] != domain.n_actions:
        raise RulesFileError(
            f"{path} holds rules for the domain {data['domain']!r} ({data['n_actions']} actions), not for "
            f"{domain.name!r} ({domain.n_actions} actions)"
        )
