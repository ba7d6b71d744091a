"""``mrplan design CONFIG``: pose a configuration with joint sliders in the browser and record
behaviors (the paper's VSPARC, §IV-B, in Meshcat).

Prints the page's URL. On the page: one slider per joint (degrees), *Record
pose* appends a behavior state, *Undo last state* drops it, *Save behavior*
writes ``NAME.behavior.yaml`` (a library behavior file, checked on save) and
``NAME.xml`` (VSPARC) into ``--out``, and *Attach module* docks a new module
(chosen with the four selector sliders) face to face. Every action is logged on
stdout. Serves until Ctrl-C or ``--serve S`` seconds.
"""

from __future__ import annotations

import argparse
import sys

from mrplan.commands._sim_common import (
    add_library_argument,
    add_param_argument,
    load,
    parse_params,
    resolve,
    serve,
)
from mrplan.errors import UsageError
from mrplan.io import emit_json


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("design", help="pose a configuration with joint sliders and "
                                             "record behaviors (Meshcat)",
                              description=__doc__.splitlines()[0])
    p.add_argument("config", metavar="CONFIG", help="a configuration (or an entry: its "
                                                    "configuration, starting from its behavior)")
    add_library_argument(p)
    p.add_argument("--out", default=".", metavar="DIR", help="where Save writes (default .)")
    p.add_argument("--name", default="designed", help="the behavior's name")
    p.add_argument("--period", type=float, default=2.0, metavar="S",
                   help="time of each recorded state (default 2 s)")
    p.add_argument("--port", type=int, default=None, help="Meshcat port on localhost")
    p.add_argument("--serve", type=float, default=None, metavar="S",
                   help="stop after S seconds instead of waiting for Ctrl-C")
    add_param_argument(p)
    p.add_argument("--json", metavar="F", default=None,
                   help="write {url, events, saved} at exit ('-' stdout)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from sim_drake.design import DesignSession
    from sim_drake.viewer import start_meshcat

    if not args.period > 0:
        raise UsageError("--period must be > 0 seconds")
    if args.serve is not None and not args.serve >= 0:
        raise UsageError("--serve must be >= 0 seconds")
    library = load(args)
    target = resolve(library, args.config, need_behavior=False)
    params = parse_params(args.param)
    out = sys.stderr if args.json == "-" else sys.stdout
    meshcat = start_meshcat(args.port)
    session = DesignSession(target.configuration, params, meshcat=meshcat, library=library,
                            name=args.name, period=args.period, out=args.out)
    if target.behavior is not None:
        session.states = list(target.behavior.states)
    print(f"mrplan design: {meshcat.web_url()}", file=out, flush=True)
    print(f"designing {target.configuration.name}: {len(session.joints)} joint sliders; "
          f"Save writes into {args.out}", file=out, flush=True)
    def tick() -> None:
        for event in session.poll():
            print(f"  {event}", file=out, flush=True)

    serve(args.serve, tick)
    if session.states and session.last_save is None:
        print(f"{len(session.states)} recorded state(s) were not saved", file=out)
    emit_json({"url": meshcat.web_url(), "configuration": session.config.name,
               "events": session.events, "saved": session.last_save}, args.json)
    session.close()
    return 0
