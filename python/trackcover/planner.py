"""Planners written in Python, run by the C++ world and Monte-Carlo engine like shipped ones."""

import collections

Param = collections.namedtuple("Param", "name type default min max choices doc")
Param.__new__.__defaults__ = (None, None, (), "")
Param.__doc__ = """A planner parameter: name, type ("float", "int", "bool" or "choice"), default,
optional inclusive min and max, the choices of a "choice", and a one-line doc. Values given to
tc.plan/run/montecarlo are checked against it exactly as a scenario file's are."""

_TYPES = {"float": "float", float: "float", "int": "int", int: "int", "bool": "bool",
          bool: "bool", "choice": "choice"}


class Planner:
    """Base class of a planner written in Python.

    The constructor receives the declared parameters as keyword arguments. The world calls
    ``setup(scenario, initial_states)`` once (states: (n, state dim) array) and then
    ``act(observation)`` at the start of every step; it must return an (n, 2) array of controls
    (components outside [-1, 1] are clamped by the world and counted). ``observation`` has
    ``step``, ``time``, ``states``, ``positions`` (n, 2) and ``detections`` (every
    tc.Detection so far); it never holds the target's true track. Optionally
    ``planned_path(i)`` returns an (P, 2) array of where vehicle i means to go (drawn in
    frames). Randomness must come from generators seeded from the scenario's seed, so runs stay
    reproducible.
    """

    def __init__(self, **params):
        self.params = params

    def setup(self, scenario, initial_states):
        pass

    def act(self, observation):
        raise NotImplementedError("a tc.Planner subclass must define act(observation)")


_registry = {}


def register_planner(name, cls, params=(), summary=""):
    """Makes `cls` (a Planner subclass) available as planner `name` to plan, run and
    montecarlo, beside the shipped planners, with typed `params` (a list of tc.Param)."""
    if not (isinstance(cls, type) and issubclass(cls, Planner)):
        raise TypeError("register_planner: cls must be a subclass of trackcover.Planner")
    if not isinstance(name, str) or not name or "," in name:
        raise ValueError("register_planner: name must be a non-empty string without commas")
    from . import _trackcover
    if name in {n for n, _, _ in _trackcover._builtin_planners()}:
        raise ValueError("register_planner: '%s' is a shipped planner's name" % name)
    decls = []
    for p in params:
        p = Param(*p) if not isinstance(p, Param) else p
        if p.type not in _TYPES:
            raise ValueError("parameter '%s': type must be float, int, bool or choice" % p.name)
        decls.append((p.name, _TYPES[p.type], p.default, p.min, p.max, list(p.choices), p.doc))
    _registry[name] = (cls, summary or (cls.__doc__ or "").strip().split("\n")[0], decls)


def unregister_planner(name):
    """Removes a planner registered from Python."""
    _registry.pop(name, None)


def registered_planners():
    """The planners registered from Python, as dicts (name, summary, params)."""
    return [{"name": n, "summary": s, "params": [dict(zip(Param._fields, d)) for d in decls]}
            for n, (cls, s, decls) in _registry.items()]


def _registered_entries():
    return [(n, cls, s, decls) for n, (cls, s, decls) in _registry.items()]
