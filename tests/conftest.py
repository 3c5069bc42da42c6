import os
import sys

# torch (SB3's models, the DQN) with one thread, as everywhere in the project: small networks on
# two cores train ~10× faster so. Set before anything imports torch.
os.environ.setdefault("OMP_NUM_THREADS", "1")

from hypothesis import HealthCheck, Phase, settings

sys.path.insert(0, os.path.dirname(__file__))

# Property tests are many small examples: no deadline (a shared CPU stalls at times), and
# a fixed budget so the suite stays fast in CI.
settings.register_profile(
    "tmo",
    deadline=None,
    max_examples=120,
    derandomize=True,  # the same examples on every run: what CI catches, a rerun catches again
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "thorough", deadline=None, max_examples=2000, suppress_health_check=[HealthCheck.too_slow]
)
# scripts/mutation.sh: the same examples, but a failure is not shrunk (a mutant is killed by the
# first failing example; shrinking it only costs time)
settings.register_profile(
    "mutation",
    parent=settings.get_profile("tmo"),
    phases=[Phase.explicit, Phase.reuse, Phase.generate],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "tmo"))
