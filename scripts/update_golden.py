"""Re-pin the quick protocol's key figures (tests/golden/quick*.json, this machine's): `python scripts/update_golden.py`.

Runs `tmo reproduce --quick`, writes the figures, and prints what changed — which belongs in the
commit message. Only for a change of results that is meant (docs/testing.md).
"""

import json
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from golden_figures import GOLDEN, GOLDEN_DIR, key_figures, machine_name

with tempfile.TemporaryDirectory() as scratch:
    out = Path(scratch) / "quick"
    subprocess.run(
        [sys.executable, "-c", "from tmo.cli import app; app()", "reproduce", "--quick", "--out", str(out)],
        check=True,
    )
    new = key_figures(out)
# the first machine's pin is quick.json; every other kind of machine has its own
first = json.loads(GOLDEN.read_text()) if GOLDEN.is_file() else None
target = (
    GOLDEN
    if first is None or first["machine"] == new["machine"]
    else (GOLDEN_DIR / f"quick-{machine_name(new['machine'])}.json")
)
old = json.loads(target.read_text()) if target.is_file() else {"figures": {}}
GOLDEN_DIR.mkdir(exist_ok=True)
target.write_text(json.dumps(new, indent=1, sort_keys=True) + "\n")
print(f"pinned in {target}")
changed = [
    f"{key}: {old['figures'].get(key)} -> {value}"
    for key, value in new["figures"].items()
    if old["figures"].get(key) != value
]
print("\n".join(changed) if changed else "no figure changed")
