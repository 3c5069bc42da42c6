"""Algorithm 1 written out plainly, action by action in probability space, as a test oracle.

It follows the project's two readings (docs/overlays.md): overlays are applied one after another
to all actions (lines 7–8 overlay-major), and a transfer either moves (the text), copies
(line 13 as printed) or replaces (beyond the paper: the target takes the larger of its own
probability and l* times its source's; each source keeps 1 − the largest degree any of its
targets claims). No logs, no caches, no vectorization.
"""

import numpy as np


def reference_shape(state, probs, overlays, tau=0.0, feasible=None):
    """`overlays`: (kind, compiled rule, mode) in the order added. Returns the unnormalized π̂."""
    pi = [float(p) for p in probs]
    n = len(pi)
    ordered = sorted(overlays, key=lambda o: o[0] != "transfer")  # line 5, stable
    for kind, compiled, mode in ordered:
        if not compiled.pre(state) > tau:
            continue
        post = np.asarray(compiled.post(state))
        new = list(pi)
        if kind == "prohibit":
            for i in range(n):
                new[i] = (1.0 - post[i]) * pi[i]  # line 10
        elif kind == "permit":
            for i in range(n):
                new[i] = post[i] * pi[i]  # line 15
        else:
            source, best = [0] * n, [0.0] * n
            for i in range(n):  # line 12
                if feasible is not None and not feasible[i]:
                    continue
                for j in range(n):  # feasible sources only; the lowest index on ties
                    if j != i and (feasible is None or feasible[j]) and post[i, j] > best[i]:
                        source[i], best[i] = j, float(post[i, j])
            if mode == "copy":
                for i in range(n):
                    new[i] = (1.0 - best[i]) * pi[i] + best[i] * pi[source[i]]  # line 13
            elif mode == "replace":
                demand = [0.0] * n
                for i in range(n):
                    if best[i] > 0:
                        demand[source[i]] = max(demand[source[i]], best[i])
                for i in range(n):
                    new[i] = max((1.0 - demand[i]) * pi[i], best[i] * pi[source[i]])
            else:
                # move, from its documented meaning: each target asks its source for a share l*
                # of the source's probability; a source gives what it is asked, or all it has when
                # asked for more, split in proportion to the asks; what it gives, it no longer has.
                asked = [0.0] * n
                for i in range(n):
                    if best[i] > 0:
                        asked[source[i]] += best[i]
                given = [min(1.0, asked[j]) * pi[j] for j in range(n)]  # probability leaving j
                new = [pi[j] - given[j] if asked[j] < 1.0 else 0.0 for j in range(n)]
                for i in range(n):
                    if best[i] > 0:
                        new[i] += given[source[i]] * best[i] / asked[source[i]]
        pi = new
    return np.array(pi)
