"""``bigactor readings``: every place the code reads the thesis one way of several, the
thesis text, the default and the alternatives.

    >>> import io
    >>> from checker.cli.main import main
    >>> out = io.StringIO()
    >>> main(["readings"], stdout=out)
    0
    >>> print(*out.getvalue().splitlines()[:4], sep="\\n")
    nil (Fig 3.13 ⟨nil⟩)
      thesis: ⟨nil, a⟩ ⟨α, [E ⊢ nil]_a | host | μ | η | B⟩ → ⟨α | host | μ | η | B⟩: a leaves α; host is unchanged.
      keep-host (default): host(a) stays defined, so a's pending requests can still be served (the rule as written)
      drop-host: a leaves host too (the former D5): its pending requests wait for ever
"""

from __future__ import annotations

import json
from argparse import Namespace

from semantics.readings import READINGS


def readings_command(args: Namespace) -> int:
    out = args.stdout
    if args.json:
        data = [
            {
                "name": r.name,
                "where": r.where,
                "thesis": r.thesis,
                "default": r.default,
                "values": [{"value": v, "meaning": m} for v, m in r.values],
            }
            for r in READINGS
        ]
        print(json.dumps(data, indent=2, ensure_ascii=False), file=out)
        return 0
    for k, r in enumerate(READINGS):
        if k:
            print(file=out)
        print(f"{r.name} ({r.where})", file=out)
        print(f"  thesis: {r.thesis}", file=out)
        for value, meaning in r.values:
            print(f"  {value}{' (default)' if value == r.default else ''}: {meaning}", file=out)
    print("\nChoose with `reading NAME = VALUE;` in a spec, or --reading NAME=VALUE on a command.", file=out)
    return 0
