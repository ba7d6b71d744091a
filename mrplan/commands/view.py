"""``mrplan view CONFIG|ENTRY``: show a configuration in the browser (Meshcat) and play behaviors.

Prints the page's URL and serves until Ctrl-C (or ``--serve S`` seconds). With
an entry or ``configuration.behavior`` the behavior is simulated (contact,
servos, magnets that let go) and published as a recording the page replays;
with a configuration, the page has a *play NAME* button for each of its
behaviors that does the same.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass

from library.model import joint_names
from mrplan.commands._sim_common import (
    Progress,
    add_library_argument,
    add_param_argument,
    load,
    parse_params,
    resolve,
    serve,
)
from mrplan.errors import UsageError
from mrplan.io import emit_json
from sim_drake.dynamics import CommandSchedule, Terrain


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("view", help="show a configuration in 3D in the browser and play "
                                           "its behaviors (Meshcat)",
                              description=__doc__.splitlines()[0])
    p.add_argument("target", metavar="CONFIG|ENTRY",
                   help="a configuration, an entry id, or configuration.behavior")
    add_library_argument(p)
    p.add_argument("--port", type=int, default=None,
                   help="Meshcat port on localhost (default: the first free one from 7000)")
    p.add_argument("--serve", type=float, default=None, metavar="S",
                   help="stop after S seconds instead of waiting for Ctrl-C")
    p.add_argument("--terrain", default="flat", metavar="T", help="terrain for the behavior")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="seconds of behavior to simulate")
    add_param_argument(p)
    p.add_argument("--json", metavar="F", default=None,
                   help="write {url, configuration, behavior, simulation} ('-' stdout)")
    p.set_defaults(func=run)


@dataclass
class ViewResult:
    url: str
    configuration: str
    behavior: str | None
    simulation: object | None


def run(args: argparse.Namespace) -> int:
    from sim_drake.viewer import ConfigurationScene, play, start_meshcat

    if args.serve is not None and not args.serve >= 0:
        raise UsageError("--serve must be >= 0 seconds")
    library = load(args)
    target = resolve(library, args.target, need_behavior=False)
    params = parse_params(args.param)
    terrain = Terrain.parse(args.terrain)
    out = sys.stderr if args.json == "-" else sys.stdout
    meshcat = start_meshcat(args.port)
    print(f"mrplan view: {meshcat.web_url()}", file=out, flush=True)
    config, behavior = target.configuration, target.behavior
    result = None
    buttons: dict[str, tuple[object, int]] = {}
    if behavior is None:
        scene = ConfigurationScene(config, meshcat, params, prefix="view")
        scene.show()
        scene.frame()
        print(f"showing {config.name} ({len(config)} modules)", file=out, flush=True)
        for b in target.library.behaviors_of(config.name):
            name = f"play {b.name}"
            meshcat.AddButton(name)
            buttons[name] = (b, 0)
        if buttons:
            print(f"the page's controls play its behaviors: {', '.join(buttons)}", file=out,
                  flush=True)
    else:
        q0 = CommandSchedule(config, behavior, tuple(joint_names(config))).q0
        scene = ConfigurationScene(config, meshcat, params, prefix="view")
        scene.show(q0)
        scene.frame()
        result = play(config, behavior, meshcat, params, terrain=terrain,
                      duration=args.duration, progress=Progress("simulating"),
                      entry=target.entry)
        scene.delete()
        print(result.summary(), file=out)
        print("the run is published as a recording: use the page's Animation controls",
              file=out, flush=True)
    emit_json(ViewResult(meshcat.web_url(), config.name,
                         behavior.name if behavior else None, result), args.json)
    print("serving; Ctrl-C to stop" if args.serve is None else
          f"serving for {args.serve:g} s", file=out, flush=True)
    if not buttons:
        serve(args.serve)
        return 0

    def tick() -> None:
        for name, (b, seen) in list(buttons.items()):
            clicks = meshcat.GetButtonClicks(name)
            if clicks > seen:
                buttons[name] = (b, clicks)
                scene.delete()
                r = play(config, b, meshcat, params, terrain=terrain,
                         duration=args.duration)
                print(f"  {r.summary()}", file=out, flush=True)

    serve(args.serve, tick)
    return 0
