"""Shared by ``mrplan simulate``, ``view`` and ``design``: targets, libraries, parameters, progress.

A target is an entry id (``snake7.climbDown``), ``configuration.behavior``, or a
configuration name alone; it is looked up in the shipped library or the one
given with ``--library DIR``.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import signal
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from types import MappingProxyType

from library.files import load_library, shipped_library
from library.model import Behavior, Configuration, Joint
from library.properties import Library
from mrplan.errors import UsageError
from sim_drake.params import DEFAULT, MotorParams, Params


@dataclass(frozen=True)
class Target:
    library: Library
    configuration: Configuration
    behavior: Behavior | None
    entry: str | None


def add_library_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument("--library", metavar="DIR", default=None,
                   help="library directory (default: the shipped SMORES-EP library)")


def add_param_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="override a physical parameter, e.g. module.wheel_radius=0.042, "
                        "motor.tilt.torque=3.2 or ground_friction=0.4 (SI units); repeatable")


def load(args: argparse.Namespace) -> Library:
    return load_library(args.library) if args.library else shipped_library()


def resolve(library: Library, text: str, *, need_behavior: bool = True) -> Target:
    """An entry id, ``configuration.behavior``, or (``need_behavior=False``) a configuration."""
    if text in {e.id for e in library.entries}:
        e = library.entry(text)
        return Target(library, library.configuration_of(e), library.behavior_of(e), e.id)
    if text in library:
        if need_behavior:
            names = ", ".join(b.name for b in library.behaviors_of(text)) or "none"
            raise UsageError(f"'{text}' is a configuration; name one of its behaviors as "
                             f"{text}.BEHAVIOR (behaviors: {names})")
        return Target(library, library.configuration(text), None, None)
    config_name, dot, behavior_name = text.partition(".")
    if not dot:
        library.configuration(text)  # raises with a suggestion
    config = library.configuration(config_name)
    behavior = library.behavior(config_name, behavior_name)
    entries = [e.id for e in library.entries_of(config_name) if e.behavior == behavior_name]
    return Target(library, config, behavior, entries[0] if entries else None)


def parse_params(assignments: list[str], base: Params = DEFAULT) -> Params:
    """``base`` with ``NAME=VALUE`` overrides (module.X, motor.JOINT.torque|speed, or X)."""
    params = base
    for text in assignments:
        name, eq, value_text = text.partition("=")
        try:
            value = float(value_text)
        except ValueError:
            raise UsageError(f"--param {text}: expected NAME=NUMBER") from None
        if not eq or not math.isfinite(value):
            raise UsageError(f"--param {text}: expected NAME=NUMBER")
        parts = name.strip().split(".")
        try:
            if parts[0] == "module" and len(parts) == 2:
                params = dataclasses.replace(params, module=dataclasses.replace(
                    params.module, **{parts[1]: value}))
            elif parts[0] == "motor" and len(parts) == 3:
                joint = Joint(parts[1])
                motors = dict(params.motors)
                motors[joint] = dataclasses.replace(motors[joint], **{parts[2]: value}) \
                    if parts[2] in {f.name for f in dataclasses.fields(MotorParams)} \
                    else _bad(text)
                params = dataclasses.replace(params, motors=MappingProxyType(motors))
            elif len(parts) == 1 and parts[0] in {f.name for f in dataclasses.fields(Params)
                                                  if f.metadata}:
                params = dataclasses.replace(params, **{parts[0]: value})
            else:
                _bad(text)
        except (TypeError, ValueError) as exc:
            raise UsageError(f"--param {text}: {exc}") from None
    return params


def _bad(text: str):
    raise UsageError(f"--param {text}: unknown parameter (see sim_drake.params)")


class Progress:
    """A one-line progress bar on a terminal (stderr); silent otherwise."""

    def __init__(self, label: str, stream=None, width: int = 30):
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty()
        self.label, self.width = label, width
        self.start = time.monotonic()
        self._last = 0.0

    def __call__(self, done: float, total: float) -> None:
        if not self.enabled or total <= 0:
            return
        now = time.monotonic()
        if done < total and now - self._last < 0.1:
            return
        self._last = now
        frac = min(1.0, done / total)
        fill = int(frac * self.width)
        elapsed = now - self.start
        eta = elapsed * (1 - frac) / frac if frac > 0 else math.inf
        tail = f"eta {eta:4.0f} s" if math.isfinite(eta) else "eta    ? s"
        count = f"{done:g}/{total:g}" if float(total).is_integer() and float(done).is_integer() \
            else f"{100 * frac:3.0f}%"
        self.stream.write(f"\r{self.label} [{'#' * fill}{'.' * (self.width - fill)}] "
                          f"{count} {tail}")
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


def serve(seconds: float | None, tick: Callable[[], None] | None = None,
          period: float = 0.05) -> None:
    """Block until Ctrl-C, SIGTERM or ``seconds`` (``None``: no limit), calling ``tick``
    every ``period`` seconds meanwhile; the previous signal handlers are restored."""
    stop = threading.Event()
    previous = {s: signal.signal(s, lambda *_: stop.set()) for s in (signal.SIGINT,
                                                                     signal.SIGTERM)}
    deadline = None if seconds is None else time.monotonic() + seconds
    try:
        if tick is None:
            stop.wait(seconds)
            return
        while not stop.is_set() and (deadline is None or time.monotonic() < deadline):
            tick()
            stop.wait(period)
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
