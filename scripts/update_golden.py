"""Re-pin the quick protocol's key figures (tests/golden/quick.json): `python scripts/update_golden.py`.

Runs `tmo reproduce --quick`, writes the figures, and prints what changed — which belongs in the
commit message. Only for a change of results that is meant (docs/testing.md).
"""

import json
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from golden_figures import GOLDEN, key_figures

with tempfile.TemporaryDirectory() as scratch:
    out = Path(scratch) / "quick"
    subprocess.run(
        [sys.executable, "-c", "from tmo.cli import app; app()", "reproduce", "--quick", "--out", str(out)],
        check=True,
    )
    new = key_figures(out)
old = json.loads(GOLDEN.read_text()) if GOLDEN.is_file() else {"figures": {}}
GOLDEN.parent.mkdir(exist_ok=True)
GOLDEN.write_text(json.dumps(new, indent=1, sort_keys=True) + "\n")
changed = [
    f"{key}: {old['figures'].get(key)} -> {value}"
    for key, value in new["figures"].items()
    if old["figures"].get(key) != value
]
print("\n".join(changed) if changed else "no figure changed")
