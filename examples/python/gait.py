"""gait.py - the gait library from Python through ctypes (no compiled extension).

Loads libgait.so and exposes the evaluation, the environment, the design
vector and the step API. Values are SI units and radians, as in gait.h.
Results come back as plain Python lists and dicts; NumPy arrays where NumPy is
installed and asked for (``frames_to_arrays``).

The library is looked for in $GAIT_LIB, then ../../build/libgait.so next to
this file (a source tree), then on the system's library path.

    import gait
    r = gait.evaluate()                       # the shipped gait, level, 10 s
    print(r["objective"], r["speed"])
    r = gait.evaluate(env=gait.env(incline=0.05, load=8.0, duration=5.0))
    r = gait.evaluate(env=gait.env(terrain="step:-0.02@5"))  # docs/terrain.md
    r = gait.evaluate(*gait.preset("weak60"))  # params, env and the preset's model
    rs = gait.evaluate_many([gait.preset(n) for n in ("level", "load8")], threads=2)
    sim = gait.Sim(gait.default_params())
    while sim.step():
        f = sim.frame()                       # dict: t, q, qd, moment, ...
    m = gait.Model()                          # the model as data (docs/spec.md)
    m.set("mtu.SOL.fmax", 1600)
    r = gait.evaluate(model=m)
"""
import collections
import concurrent.futures
import ctypes
import ctypes.util
import math
import os

NQ, NMUSCLE, NPARAM = 9, 16, 74
END_NAMES = {0: "running", 1: "time", 2: "fall", 3: "range", 4: "integrator", 5: "budget"}
BUDGET_STATUSES = (-2, -3, -4)  # GAIT_EMAXSTEPS, GAIT_EMAXEVALS, GAIT_EHMIN
COORDS = ["x", "y", "lean", "hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"]
MUSCLES = [m + "_" + s for s in ("r", "l")
           for m in ("ILPSO", "GMAX", "HAMS", "RF", "VAS", "GAS", "SOL", "TA")]
MODE_STANCE = 0
DOPRI5, RKC = 0, 1  # gait_env.integrator

# A gait_sim is used only through pointers, so Python never needs its layout;
# the buffer must only be at least sizeof(gait_sim) (about 28 kB; checked by
# tests/test_python.py against `gait version`).
SIM_BYTES = 1 << 20

# A gait_spec (the model as data, docs/spec.md) is likewise only passed by
# pointer: Python keeps it as an opaque buffer and reads and writes its
# fields through the text form (gait_spec_format / gait_spec_parse), so the
# 284 fields need no ctypes mirror. The library reads and writes exactly
# sizeof(gait_spec) bytes of it; the C API has no sizeof for it, but
# gait_model holds a gait_spec, so sizeof(gait_spec) < sizeof(gait_model)
# (`gait version` prints the sizes, tests/test_python.py checks it
# against this). 16 kB leaves room for any growth.
SPEC_BYTES = 1 << 14


TERRAIN_FLAT, TERRAIN_POINTS, TERRAIN_ROUGH = 0, 1, 2  # gait_terrain.kind
TERRAIN_MAXPOINT = 128  # GAIT_TERRAIN_MAXPOINT


class Terrain(ctypes.Structure):
    """struct gait_terrain (gait.h; docs/terrain.md): the ground's height
    profile on the incline. Make one with terrain("step:-0.05@5"),
    terrain("rough:0.02:0.5:7"), terrain("file:PATH") or terrain_points()."""
    _fields_ = [("kind", ctypes.c_long), ("count", ctypes.c_long),
                ("amplitude", ctypes.c_double), ("cell", ctypes.c_double),
                ("start", ctypes.c_double), ("seed", ctypes.c_ulong),
                ("x", ctypes.c_double * TERRAIN_MAXPOINT),
                ("h", ctypes.c_double * TERRAIN_MAXPOINT)]


class Env(ctypes.Structure):
    """struct gait_env (gait.h)."""
    _fields_ = [(n, ctypes.c_double) for n in
                ("incline", "load", "duration", "target_speed", "rtol", "atol",
                 "h_init", "h_min", "h_max")] + \
               [("max_steps", ctypes.c_long), ("max_evals", ctypes.c_long),
                ("integrator", ctypes.c_long)] + \
               [(n, ctypes.c_double) for n in
                ("push_fx", "push_fy", "push_start", "push_duration")] + \
               [("locate_events", ctypes.c_long), ("device_off_t", ctypes.c_double),
                ("terrain", Terrain)]


class Result(ctypes.Structure):
    """struct gait_result (gait.h)."""
    _fields_ = [(n, ctypes.c_double) for n in
                ("objective", "j_fail", "j_vel", "j_head", "j_effort", "t_fall", "t_end")] + \
               [("end_reason", ctypes.c_int), ("end_status", ctypes.c_int),
                ("distance", ctypes.c_double), ("speed", ctypes.c_double),
                ("heel_strikes", ctypes.c_int), ("heel_strikes_leg", ctypes.c_int * 2),
                ("metabolic", ctypes.c_double), ("hpe", ctypes.c_double),
                ("steps", ctypes.c_long), ("rejected", ctypes.c_long), ("evals", ctypes.c_long),
                ("device_power", ctypes.c_double), ("device_power_pos", ctypes.c_double)]


# The keys of a result dict (evaluate, evaluate_many, Sim.result): gait_result's
# fields and "end", with their units and meaning (model.md sec. 11; gait.h).
RESULT_KEYS = {
    "objective": ("-", "R = 500000 j_fail + 50 j_vel + 25 j_head + j_effort"),
    "j_fail": ("-", "(T - T_fall) / T_fall; 0 for a run that walked the duration"),
    "j_vel": ("(m/s)^2", "mean squared step-velocity error beyond the dead band"),
    "j_head": ("(m/s)^2", "mean squared head-minus-COM velocity beyond the dead band"),
    "j_effort": ("W/kg", "muscle metabolic power + 0.005 HPE, per kg of body + load"),
    "t_fall": ("s", "time the run stopped early (any end but 'time'), else the duration"),
    "t_end": ("s", "simulated time reached"),
    "end_reason": ("-", "enum gait_end: 1 time, 2 fall, 3 range, 4 integrator, 5 budget"),
    "end": ("-", "end_reason as a word: time, fall, range, integrator, budget"),
    "end_status": ("-", "0, or the gait_status of an integrator or budget end (-2, -3, -4)"),
    "distance": ("m", "forward COM displacement along the ground"),
    "speed": ("m/s", "distance / t_end"),
    "heel_strikes": ("-", "heel strikes, both legs"),
    "heel_strikes_leg": ("-", "[right, left] heel strikes"),
    "metabolic": ("W", "mean muscle metabolic power over the 100 Hz samples (no basal)"),
    "hpe": ("N^2 m^2", "mean hyperextension penalty (sum of squared limit torques)"),
    "steps": ("-", "accepted integrator steps"),
    "rejected": ("-", "rejected integrator steps"),
    "evals": ("-", "derivative calls"),
    "device_power": ("W", "mean mechanical power of the devices (exo, AFO) into the ankles"),
    "device_power_pos": ("W", "mean of its positive part"),
}

# The keys of a frame dict (Sim.frame, Sim.frame_at, Sim.frames): gait_frame.
FRAME_KEYS = {
    "t": ("s", "time"),
    "q": ("m, rad", "the 9 coordinates, in the order of COORDS"),
    "qd": ("m/s, rad/s", "their rates"),
    "moment": ("N m", "net internal joint moment of muscles and limits, hip_r knee_r ankle_r "
               "hip_l knee_l ankle_l: hip extensor +, knee extensor +, ankle plantarflexor +"),
    "limit_torque": ("N m", "the soft joint limits' part of moment"),
    "muscle_force": ("N", "MTU (tendon) force, in the order of MUSCLES"),
    "muscle_act": ("-", "activation"),
    "muscle_exc": ("-", "excitation (the controller's output)"),
    "muscle_len": ("-", "fibre length l_CE / l_opt"),
    "muscle_vel": ("m/s", "contractile velocity (shortening -)"),
    "grf": ("N", "[[forward, normal], ...] per foot (right, left), in the ground's frame"),
    "com": ("m", "whole-body COM (world)"),
    "com_vel": ("m/s", "its velocity"),
    "head_vel": ("m/s", "head velocity (world)"),
    "metabolic": ("W", "muscle metabolic power now (no basal)"),
    "mode": ("-", "gait mode per leg: 0 stance, 1 early swing, 2 late swing"),
    "touch": ("-", "foot in contact, per leg (0/1)"),
}


class Frame(ctypes.Structure):
    """struct gait_frame (gait.h)."""
    _fields_ = [("t", ctypes.c_double), ("q", ctypes.c_double * NQ), ("qd", ctypes.c_double * NQ),
                ("moment", ctypes.c_double * 6), ("limit_torque", ctypes.c_double * 6),
                ("muscle_force", ctypes.c_double * NMUSCLE), ("muscle_act", ctypes.c_double * NMUSCLE),
                ("muscle_exc", ctypes.c_double * NMUSCLE), ("muscle_len", ctypes.c_double * NMUSCLE),
                ("muscle_vel", ctypes.c_double * NMUSCLE), ("grf", (ctypes.c_double * 2) * 2),
                ("com", ctypes.c_double * 2), ("com_vel", ctypes.c_double * 2),
                ("head_vel", ctypes.c_double * 2), ("metabolic", ctypes.c_double),
                ("mode", ctypes.c_int * 2), ("touch", ctypes.c_int * 2)]


# `make install` writes the installed library's path here in its copy of
# this file (PYTHONDIR/gait.py), so that an installed module finds its
# library without GAIT_LIB.
_INSTALLED_LIB = None


def _find_library():
    here = os.path.dirname(os.path.abspath(__file__))
    for path in (os.environ.get("GAIT_LIB"), _INSTALLED_LIB,
                 os.path.join(here, "..", "..", "build", "libgait.so")):
        if path and os.path.exists(path):
            return path
    return ctypes.util.find_library("gait")


def _load(path=None):
    path = path or _find_library()
    if not path:
        raise OSError("libgait.so not found: build it (make) or set GAIT_LIB")
    lib = ctypes.CDLL(path)
    D, I, P = ctypes.c_double, ctypes.c_int, ctypes.POINTER
    sigs = {
        "gait_version": (ctypes.c_char_p, []),
        "gait_version_number": (I, []),
        "gait_status_string": (ctypes.c_char_p, [I]),
        "gait_param_count": (I, []),
        "gait_param_name": (ctypes.c_char_p, [I]),
        "gait_param_unit": (ctypes.c_char_p, [I]),
        "gait_param_lower": (D, [I]),
        "gait_param_upper": (D, [I]),
        "gait_params_default": (None, [P(D)]),
        "gait_params_guess": (None, [P(D)]),
        "gait_params_parse": (I, [ctypes.c_char_p, ctypes.c_size_t, P(D), P(I)]),
        "gait_params_parse_why": (I, [ctypes.c_char_p, ctypes.c_size_t, P(D), P(I),
                                      P(ctypes.c_char_p)]),
        "gait_preset_count": (I, []),
        "gait_preset_name": (ctypes.c_char_p, [I]),
        "gait_preset_description": (ctypes.c_char_p, [I]),
        "gait_preset": (I, [I, P(D), P(Env)]),
        "gait_preset_model": (ctypes.c_char_p, [I]),
        "gait_preset_spec": (I, [I, ctypes.c_void_p]),
        "gait_env_default": (None, [P(Env)]),
        "gait_env_check": (I, [P(Env)]),
        "gait_env_invalid": (ctypes.c_char_p, [P(Env), P(ctypes.c_char_p)]),
        "gait_env_range": (ctypes.c_char_p, [ctypes.c_char_p]),
        "gait_eval": (I, [P(D), P(Env), P(Result)]),
        "gait_sim_init": (I, [ctypes.c_void_p, P(D), P(Env)]),
        "gait_sim_step": (I, [ctypes.c_void_p]),
        "gait_sim_time": (D, [ctypes.c_void_p]),
        "gait_sim_done": (I, [ctypes.c_void_p]),
        "gait_sim_frame": (None, [ctypes.c_void_p, P(Frame)]),
        "gait_sim_advance": (I, [ctypes.c_void_p, D]),
        "gait_sim_frame_at": (I, [ctypes.c_void_p, D, P(Frame)]),
        "gait_sim_result": (None, [ctypes.c_void_p, P(Result)]),
        "gait_spec_default": (None, [ctypes.c_void_p]),
        "gait_spec_invalid": (ctypes.c_char_p, [ctypes.c_void_p, P(ctypes.c_char_p)]),
        "gait_spec_parse": (I, [ctypes.c_char_p, ctypes.c_size_t, ctypes.c_void_p, P(I),
                                P(ctypes.c_char_p)]),
        "gait_spec_format": (ctypes.c_size_t, [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t]),
        "gait_eval_spec": (I, [P(D), P(Env), ctypes.c_void_p, P(Result)]),
        "gait_sim_init_spec": (I, [ctypes.c_void_p, P(D), P(Env), ctypes.c_void_p]),
        "gait_terrain_set": (I, [P(Terrain), ctypes.c_char_p, P(ctypes.c_char_p)]),
        "gait_terrain_parse": (I, [ctypes.c_char_p, ctypes.c_size_t, P(Terrain), P(I),
                                   P(ctypes.c_char_p)]),
        "gait_terrain_invalid": (ctypes.c_char_p, [P(Terrain), P(I), P(ctypes.c_char_p)]),
        "gait_terrain_height": (D, [P(Terrain), D, P(D)]),
    }
    for name, (res, args) in sigs.items():
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = res, args
    return lib


lib = _load()


class GaitError(Exception):
    """A library call returned an error status (and, where the library says
    more, what was wrong: the message)."""

    def __init__(self, status, message=None):
        super().__init__(message or lib.gait_status_string(status).decode())
        self.status = status


class ParseError(GaitError):
    """A parameter or model text the library refused (GAIT_EPARSE): the
    1-based line, the library's reason (gait_params_parse_why or
    gait_spec_parse) and the offending word; the message says all three, as
    `gait eval --params` does."""

    def __init__(self, status, line, reason, word, message):
        super().__init__(status, message)
        self.line, self.reason, self.word = line, reason, word


def _parse_message(data, line, reason):
    """(word, message) for a parse error of data (bytes) at line: the word
    the reason is about, quoted as the tool quotes it."""
    text = data.split(b"\n")[line - 1] if 0 < line <= data.count(b"\n") + 1 else b""
    text = text.split(b"#", 1)[0]
    words = text.replace(b"\t", b" ").replace(b"\r", b" ").split(b" ")
    words = [w for w in words if w]
    show = lambda b: "".join(chr(c) if 0x20 <= c < 0x7f else "\\x%02x" % c for c in b[:40])
    name = show(words[0]) if words else ""
    value = show(words[1]) if len(words) > 1 else ""
    if reason.startswith("unknown design variable") or reason.startswith("unknown model field"):
        return name, "line %d: %s '%s'" % (line, reason, name)
    if reason.startswith("not an integer"):
        return value, "line %d: '%s' is %s" % (line, value, reason)
    if reason.startswith("no value"):
        return name, "line %d: no value after '%s'" % (line, name)
    if reason.startswith("not a") or reason.startswith("not finite"):
        return value, "line %d: '%s' is %s" % (line, value, reason)
    if reason.startswith("out of range"):
        return value, "line %d: value %s %s" % (line, value, reason)
    if reason.startswith("trailing text"):
        rest = show(b" ".join(words[2:]))
        return rest, "line %d: %s: '%s'" % (line, reason, rest)
    return "", "line %d: %s" % (line, reason)


def _check_env(e):
    """Raises GaitError (GAIT_EINVAL) naming the first invalid field of e with
    its value and allowed range, as the tools do; e may be None."""
    if e is None:
        return
    rng = ctypes.c_char_p()
    field = lib.gait_env_invalid(ctypes.byref(e), ctypes.byref(rng))
    if field:
        f = field.decode()
        v = getattr(e, f, None)
        if f.startswith("terrain"):
            idx = ctypes.c_int(-1)
            lib.gait_terrain_invalid(ctypes.byref(e.terrain), ctypes.byref(idx), None)
            sub = f.split(".", 1)[1] if "." in f else None
            v = getattr(e.terrain, sub, None) if sub else None
            if sub in ("x", "h"):
                f, v = "%s[%d]" % (f, idx.value), v[idx.value]
            raise GaitError(-1, "invalid environment: %s = %s is outside %s" % (
                f, "%.10g" % v if isinstance(v, float) else v, rng.value.decode()))
        if f == "incline":
            msg = "invalid environment: incline = %.10g deg (%.4g rad) is outside (-45, 45) deg" % (
                v * 180.0 / math.pi, v)
        else:
            msg = "invalid environment: %s = %s is outside %s" % (
                f, "%.10g" % v if isinstance(v, float) else v, rng.value.decode())
        raise GaitError(-1, msg)


def version():
    return lib.gait_version().decode()


def param_names():
    return [lib.gait_param_name(i).decode() for i in range(lib.gait_param_count())]


def _vector(fill):
    p = (ctypes.c_double * NPARAM)()
    fill(p)
    return list(p)


def default_params():
    """The shipped walking gait (74 values)."""
    return _vector(lib.gait_params_default)


def guess_params():
    """The initial guess of docs/model.md sec. 9.1."""
    return _vector(lib.gait_params_guess)


def _raise_parse(st, data, line, why):
    """Raises what a failed gait_params_parse_why / gait_spec_parse call
    (status st, its line and reason) means: ParseError for GAIT_EPARSE, with
    the line, the reason and the offending word; GaitError otherwise."""
    if st == 0:
        return
    reason = why.value.decode() if why.value else lib.gait_status_string(st).decode()
    if st == -7:  # GAIT_EPARSE
        word, msg = _parse_message(data, line.value, reason)
        raise ParseError(st, line.value, reason, word, msg)
    raise GaitError(st, reason)


def parse_params(text, base=None):
    """'name value' lines over base (default: the shipped gait). A text the
    library refuses raises ParseError: e.line, e.reason, e.word, and a
    message such as "line 2: unknown design variable 'G_NOPE'"."""
    p = (ctypes.c_double * NPARAM)(*(base if base is not None else default_params()))
    data = text.encode() if isinstance(text, str) else bytes(text)
    line = ctypes.c_int(0)
    why = ctypes.c_char_p()
    st = lib.gait_params_parse_why(data, len(data), p, ctypes.byref(line), ctypes.byref(why))
    _raise_parse(st, data, line, why)
    return list(p)


def presets():
    """[(name, description)] of the shipped gaits."""
    return [(lib.gait_preset_name(i).decode(), lib.gait_preset_description(i).decode())
            for i in range(lib.gait_preset_count())]


# A shipped gait: its design vector, its environment and the model it was
# optimised with; evaluate(*preset(name)) and Sim(*preset(name)) run it as
# `gait eval --preset NAME` does.
Preset = collections.namedtuple("Preset", "params env model")


def preset(name):
    """Preset(params, env, model) of a shipped gait: gait_preset's design
    vector and environment and gait_preset_spec's model (model.md's, with
    SOL and GAS changed for the plantarflexor deficit presets). evaluate(*preset(name)) is
    `gait eval --preset NAME`, to the bit. Three values: `p, e =
    preset(name)` raises ValueError, so that no caller runs a preset's
    vector without its model by accident."""
    for i, (n, _) in enumerate(presets()):
        if n == name:
            p = (ctypes.c_double * NPARAM)()
            e = Env()
            lib.gait_preset(i, p, ctypes.byref(e))
            m = Model()
            lib.gait_preset_spec(i, m._buf)
            return Preset(list(p), e, m)
    raise KeyError(name)


def preset_model(name):
    """The Model a shipped gait was optimised with (gait_preset_spec; the
    third value of preset(name))."""
    return preset(name).model


_own_model_vectors = None


def _preset_of(params):
    """The name of the preset whose design vector params is, bit for bit,
    if that preset has a model of its own (gait_preset_model), else None."""
    global _own_model_vectors
    if _own_model_vectors is None:
        vecs = {}
        for i in range(lib.gait_preset_count()):
            if lib.gait_preset_model(i):
                p = (ctypes.c_double * NPARAM)()
                lib.gait_preset(i, p, None)
                vecs.setdefault(tuple(p), lib.gait_preset_name(i).decode())
        _own_model_vectors = vecs
    try:
        return _own_model_vectors.get(tuple(float(x) for x in params))
    except (TypeError, ValueError):
        return None


class PresetModelError(GaitError):
    """A preset's design vector given without a model (model=None) when the
    preset was optimised with a model of its own: run under model.md's it
    is not that preset's gait (it may fall), so evaluate and Sim refuse it.
    .preset names the preset; pass model=preset_model(name) (what
    evaluate(*preset(name)) does), or model=Model() to run the vector under
    model.md's on purpose."""

    def __init__(self, name):
        super().__init__(-1, "these are preset %s's parameters, optimised with a model of its own "
                             "(gait.preset_model(%r)): pass model=gait.preset_model(%r), as "
                             "gait.evaluate(*gait.preset(%r)) and `gait eval --preset %s` do, or "
                             "model=gait.Model() to run them under model.md's on purpose"
                         % (name, name, name, name, name))
        self.preset = name


def env(**fields):
    """gait_env_default() with fields changed (SI: incline in rad, load in kg;
    terrain a Terrain or a text for terrain())."""
    e = Env()
    lib.gait_env_default(ctypes.byref(e))
    for k, v in fields.items():
        if k not in dict(Env._fields_):
            raise KeyError(k)
        if k == "terrain" and not isinstance(v, Terrain):
            v = terrain(v)
        setattr(e, k, v)
    return e


class TerrainError(GaitError):
    """A terrain text or file the library refused: the reason and, for a
    file, the line (0 for the whole file); the message says both, as `gait
    eval --terrain` does."""

    def __init__(self, status, line, reason, message):
        super().__init__(status, message)
        self.line, self.reason = line, reason


def terrain_points(text):
    """A Terrain of "x h" lines (m; gait_terrain_parse). A text the library
    refuses raises TerrainError with the line and the reason."""
    t = Terrain()
    data = text.encode() if isinstance(text, str) else bytes(text)
    line = ctypes.c_int(0)
    why = ctypes.c_char_p()
    st = lib.gait_terrain_parse(data, len(data), ctypes.byref(t), ctypes.byref(line),
                                ctypes.byref(why))
    if st != 0:
        reason = why.value.decode() if why.value else lib.gait_status_string(st).decode()
        where = "line %d: " % line.value if line.value > 0 else ""
        raise TerrainError(st, line.value, reason, "terrain: %s%s" % (where, reason))
    return t


def terrain(spec="flat"):
    """A Terrain from the tools' --terrain text: "flat", "step:H@X" (m,
    negative down), "rough:A:L:SEED[:X0]" or "file:PATH" (a file of "x h"
    lines, read here). Errors raise TerrainError."""
    if spec.startswith("file:"):
        path = spec[5:]
        with open(path, "rb") as f:
            data = f.read()
        try:
            return terrain_points(data)
        except TerrainError as e:
            where = ":%d" % e.line if e.line > 0 else ""
            raise TerrainError(e.status, e.line, e.reason, "%s%s: %s" % (path, where, e.reason))
    t = Terrain()
    why = ctypes.c_char_p()
    st = lib.gait_terrain_set(ctypes.byref(t), spec.encode(), ctypes.byref(why))
    if st != 0:
        reason = why.value.decode() if why.value else lib.gait_status_string(st).decode()
        raise TerrainError(st, 0, reason, "terrain %s: %s" % (spec, reason))
    return t


def terrain_height(t, x):
    """(h, slope) of terrain t at x m along the incline (gait_terrain_height)."""
    s = ctypes.c_double()
    h = lib.gait_terrain_height(ctypes.byref(t), float(x), ctypes.byref(s))
    return h, s.value


def _dict(struct):
    out = {}
    for name, ctype in struct._fields_:
        v = getattr(struct, name)
        if hasattr(v, "__len__"):
            v = [list(x) if hasattr(x, "__len__") else x for x in v]
        out[name] = v
    return out


def _result(r):
    d = _dict(r)
    d["end"] = END_NAMES.get(r.end_reason, "unknown")
    return d


def _params(params):
    params = default_params() if params is None else list(params)
    if len(params) != NPARAM:
        raise ValueError("need %d parameters, got %d" % (NPARAM, len(params)))
    return (ctypes.c_double * NPARAM)(*params)


class ModelError(GaitError):
    """A model (gait_spec) the library refuses (GAIT_EINVAL): .field names the
    first invalid field as the text form does (e.g. "mtu.SOL.fmax") and
    .range its allowed range; the message is the tools' ("model field
    mtu.SOL.fmax out of range (allowed: (0, 1e5] N)")."""

    def __init__(self, field, range_):
        super().__init__(-1, "model field %s out of range (allowed: %s)" % (field, range_))
        self.field, self.range = field, range_


_INT_FIELDS = (".joint", ".variable")  # the integer fields of gait_spec (gait_lever)


class Model:
    """The model as data (gait_spec, docs/spec.md): model.md's constants, which
    give the golden objective to the bit, as an opaque buffer read and written
    through the library's text form ("name value" lines).

        m = gait.Model()                            # gait_spec_default
        m = gait.Model.from_file("weak.txt")        # gait_spec_parse over it
        m.set("mtu.SOL.fmax", 1600); m.get("mtu.SOL.fmax")
        m.check()                                   # ModelError: field, range
        gait.evaluate(model=m); gait.Sim(model=m)

    Parsing does not check ranges (as gait_spec_parse); check() does, and so
    does every run that takes the model."""

    def __init__(self):
        # doubles, so the buffer has a double's alignment
        self._buf = (ctypes.c_double * (SPEC_BYTES // 8))()
        lib.gait_spec_default(self._buf)

    @classmethod
    def from_text(cls, text):
        """"name value" lines (any subset of the fields, '#' comments) over
        model.md's. A text the library refuses raises ParseError (e.line,
        e.reason, e.word; "line 2: unknown model field 'nope'")."""
        m = cls()
        m.update(text)
        return m

    @classmethod
    def from_file(cls, path):
        """from_text of a model file (as `gait eval --model FILE` reads it)."""
        with open(path, "rb") as fh:
            return cls.from_text(fh.read())

    def update(self, text):
        """Parses "name value" lines over this model (gait_spec_parse); on a
        ParseError the model is left as it was."""
        data = text.encode() if isinstance(text, str) else bytes(text)
        line = ctypes.c_int(0)
        why = ctypes.c_char_p()
        st = lib.gait_spec_parse(data, len(data), self._buf, ctypes.byref(line), ctypes.byref(why))
        _raise_parse(st, data, line, why)
        return self

    def copy(self):
        m = Model()
        ctypes.memmove(m._buf, self._buf, SPEC_BYTES)
        return m

    def text(self):
        """Every field as a "name value" line (gait_spec_format, 17 significant
        digits: from_text(m.text()) is the same model to the bit)."""
        n = lib.gait_spec_format(self._buf, None, 0)
        out = ctypes.create_string_buffer(n + 1)
        lib.gait_spec_format(self._buf, out, n + 1)
        return out.value.decode()

    def fields(self):
        """{name: value} of every field, in the struct's order (ints for the
        levers' joint and variable, floats otherwise)."""
        out = {}
        for ln in self.text().splitlines():
            name, value = ln.split()
            out[name] = int(value) if name.endswith(_INT_FIELDS) else float(value)
        return out

    def names(self):
        return list(self.fields())

    def get(self, name):
        """One field's value (KeyError for an unknown name)."""
        return self.fields()[name]

    def set(self, name, value):
        """Sets one field by parsing the line "name value" (ParseError for an
        unknown name or a value that is not a finite number; ranges are
        checked by check() and by the runs)."""
        name = str(name)
        if not name or any(c in name for c in " \t\r\n#"):
            raise KeyError(name)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise TypeError("a model field takes a number, not %r" % (value,))
        v = "%d" % value if isinstance(value, int) else "%.17g" % value
        return self.update("%s %s\n" % (name, v))

    def body_mass(self):
        """kg, the sum of the bodies' masses (no load; 80 for model.md's):
        what "per kg of body" and "body weights" divide by for this model."""
        return sum(v for k, v in self.fields().items() if k.startswith("body.") and k.endswith(".mass"))

    def invalid(self):
        """(field, range) of the first invalid field (gait_spec_invalid), or
        None if the model is valid."""
        rng = ctypes.c_char_p()
        field = lib.gait_spec_invalid(self._buf, ctypes.byref(rng))
        return (field.decode(), rng.value.decode()) if field else None

    def check(self):
        """Raises ModelError naming the first invalid field and its range."""
        bad = self.invalid()
        if bad:
            raise ModelError(*bad)
        return self

    def __eq__(self, other):
        return isinstance(other, Model) and self.text() == other.text()

    def __repr__(self):
        return "<gait.Model: %d fields>" % len(self.text().splitlines())


def _spec(model):
    """The spec pointer for a model= argument (None: model.md's); an invalid
    model raises ModelError."""
    if model is None:
        return None
    if not isinstance(model, Model):
        raise TypeError("model= takes a gait.Model, not %s" % type(model).__name__)
    return model.check()._buf


def _prepare(params, env, model):
    """The checked arguments of one run: (params array, env pointer or None,
    spec or None). Raises as evaluate does."""
    _check_env(env)
    spec = _spec(model)
    if model is None and params is not None:
        name = _preset_of(params)
        if name is not None:
            raise PresetModelError(name)
    return _params(params), (ctypes.byref(env) if env is not None else None), spec


def _run(prepared):
    p, pe, spec = prepared
    r = Result()
    if spec is None:
        st = lib.gait_eval(p, pe, ctypes.byref(r))
    else:
        st = lib.gait_eval_spec(p, pe, spec, ctypes.byref(r))
    return st, r


def evaluate(params=None, env=None, model=None):
    """gait_eval (gait_eval_spec with model=, a Model): the objective and its
    terms as a dict (keys and units: RESULT_KEYS). evaluate(*preset(name))
    runs a preset with its own model, as `gait eval --preset NAME` does;
    the vector of a preset that has a model of its own, given with
    model=None, raises PresetModelError.
    A run that a budget stopped is returned too, with "end" == "budget" and
    its status in "end_status" (scored as a fall at t_end); other errors
    raise GaitError."""
    st, r = _run(_prepare(params, env, model))
    if st != 0 and st not in BUDGET_STATUSES:
        raise GaitError(st)
    return _result(r)


def evaluate_many(jobs, env=None, model=None, threads=1):
    """Evaluates many gaits on `threads` threads at once (the library is
    re-entrant and ctypes releases the GIL during each gait_eval_spec).
    Each job is a design vector, run in env with model (this call's), or a
    tuple (params, env[, model]) such as preset() returns, run with its own
    env and model (None: this call's). Every job is checked before any runs
    (the errors of evaluate). Returns the result dicts in the order of
    jobs, each the same, to the bit, as evaluate() of that job."""
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError("threads must be an integer >= 1, not %r" % (threads,))
    prepared = []
    for job in jobs:
        if isinstance(job, tuple) and len(job) in (2, 3) and not isinstance(job[0], (int, float)):
            jp, je = job[0], job[1] if job[1] is not None else env
            jm = job[2] if len(job) == 3 and job[2] is not None else model
        else:
            jp, je, jm = job, env, model
        # env and model objects are kept alive by the job list while the
        # threads read them (pointers to them are in prepared)
        prepared.append((_prepare(jp, je, jm), je, jm))
    if threads == 1 or len(prepared) < 2:
        outs = [_run(p) for p, _, _ in prepared]
    else:
        with concurrent.futures.ThreadPoolExecutor(max_workers=min(threads, len(prepared))) as pool:
            outs = list(pool.map(_run, [p for p, _, _ in prepared]))
    results = []
    for st, r in outs:
        if st != 0 and st not in BUDGET_STATUSES:
            raise GaitError(st)
        results.append(_result(r))
    return results


class Sim:
    """A running simulation (gait_sim_init / step / frame / result; with
    model=, a Model, gait_sim_init_spec: the sim keeps its own copy).
    Sim(*preset(name)) runs a preset with its model; a preset's vector that
    needs its own model, given with model=None, raises PresetModelError.
    Frames are dicts (keys and units: FRAME_KEYS), results as evaluate's."""

    def __init__(self, params=None, env=None, model=None):
        self._buf = ctypes.create_string_buffer(SIM_BYTES)
        p, pe, spec = _prepare(params, env, model)
        if spec is None:
            st = lib.gait_sim_init(self._buf, p, pe)
        else:
            st = lib.gait_sim_init_spec(self._buf, p, pe, spec)
        if st != 0:
            raise GaitError(st)

    def step(self):
        """One accepted integrator step; False once the run has ended."""
        return lib.gait_sim_step(self._buf) == 0

    @property
    def time(self):
        return lib.gait_sim_time(self._buf)

    @property
    def done(self):
        return bool(lib.gait_sim_done(self._buf))

    def frame(self):
        """The derived quantities now, as a dict of numbers and lists."""
        f = Frame()
        lib.gait_sim_frame(self._buf, ctypes.byref(f))
        return _dict(f)

    def advance(self, t):
        """gait_sim_advance: step until the run covers time t (s); False once
        it has ended. Raises GaitError for t backwards or not finite."""
        st = lib.gait_sim_advance(self._buf, float(t))
        if st not in (0, -6):
            raise GaitError(st)
        return st == 0

    def frame_at(self, t):
        """gait_sim_frame_at: the frame at exactly time t inside the last step
        (after the end: the final frame). Raises GaitError otherwise."""
        f = Frame()
        st = lib.gait_sim_frame_at(self._buf, float(t), ctypes.byref(f))
        if st not in (0, -6):
            raise GaitError(st)
        return _dict(f)

    def result(self):
        r = Result()
        lib.gait_sim_result(self._buf, ctypes.byref(r))
        return _result(r)

    def frames(self, every=1):
        """The frame now, then after every `every` steps and at the end."""
        n = 0
        yield self.frame()
        while not self.done:
            more = self.step()
            n += 1
            if n % every == 0 or not more:
                yield self.frame()


# ------------------------------------------------------------------ measures
# The measures papers report (issue 34), computed from frames as `gait eval
# --json` computes them (examples/measures.h; docs/cli.md, "gait eval"):
# units W, J, J/(kg m).

BASAL_W_PER_KG = 1.51  # model.md sec. 10, per kg of the body
JOINTS = ["hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"]  # frame["moment"] order


def _met_constants(model):
    """Per muscle: (F_max, l_opt, mass, slow fraction), and the model's
    metabolic constants, for muscle_metabolic."""
    fl = model.fields()
    per = []
    for m in MUSCLES:
        n = "mtu.%s." % m[:-2]
        fmax, lopt = fl[n + "fmax"], fl[n + "lopt"]
        per.append((fmax, lopt, fl["muscle_density"] * fmax * lopt / fl["specific_tension"],
                    fl[n + "slow"]))
    return per, tuple(fl[k] for k in ("met_act_slow", "met_act_fast", "met_maint_slow",
                                      "met_maint_fast", "met_shorten"))


def muscle_metabolic(frame, model=None, constants=None):
    """Metabolic power (W) of each MTU at a frame (MUSCLES order) of a run with
    model (None: model.md's): the library's model (model.md sec. 10) term
    for term, the contractile force recovered from the frame; the sum is
    frame["metabolic"] to rounding. constants: _met_constants(model), to
    skip reading the model at every frame."""
    per, (act_s, act_f, maint_s, maint_f, short) = constants or _met_constants(model or Model())
    hp, ln_005 = 0.5 * math.pi, math.log(0.05)
    out = []
    for i, (fmax, lopt, mass, lam) in enumerate(per):
        a, u, ln = frame["muscle_act"][i], frame["muscle_exc"][i], frame["muscle_len"][i]
        vce, force = frame["muscle_vel"][i], frame["muscle_force"][i]
        x = abs((ln - 1.0) / 0.56)
        fl = math.exp(ln_005 * x * x * x)
        fpe = ((ln - 1.0) / 0.56) * ((ln - 1.0) / 0.56) if ln > 1.0 else 0.0
        fbe = ((ln - 0.44) / 0.28) * ((ln - 0.44) / 0.28) if ln < 0.44 else 0.0
        den = a * fl + fpe
        if not den > 1e-12:
            den = 1e-12
        fce = fmax * a * fl * ((force / fmax + fbe) / den)
        g = 0.5 if ln < 0.5 else ln if ln < 1.0 else 3.0 - 2.0 * ln if ln < 1.5 else 0.0
        heat = mass * (act_s * lam * math.sin(hp * u) + act_f * (1.0 - lam) * (1.0 - math.cos(hp * u)))
        heat += mass * g * (maint_s * lam * math.sin(hp * a) + maint_f * (1.0 - lam) * (1.0 - math.cos(hp * a)))
        if vce < 0.0:  # (heat + shortening) + work, in measures.h's order: the same bits
            heat += short * force * -vce
            heat += fce * -vce
        out.append(heat)
    return out


def joint_power(frame):
    """Mechanical power (W) of each joint at a frame (JOINTS order): the net
    internal moment of muscles and limits times the joint's rate in the
    moment's sense (extension, plantarflexion +: -qd); + when the joint
    does work on the body (ankle push-off), - when it absorbs it."""
    return [frame["moment"][j] * -frame["qd"][3 + j] for j in range(6)]


def measures(params=None, env=None, model=None):
    """Runs a gait (as evaluate: measures(*preset(name)) too) and returns the
    measures of `gait eval --json` (docs/cli.md): "result" (evaluate's
    dict), "body_mass_kg", "basal_w", "cot_j_per_kg_m" and
    "cot_basal_j_per_kg_m" (whole run, per kg of body), "strides",
    "strides_speed", "strides_metabolic_w", "cot_strides_j_per_kg_m",
    "cot_basal_strides_j_per_kg_m" (the analysed strides: right heel strike
    to right heel strike from the 3rd), "muscle_samples" and
    "muscle_metabolic_w" ({muscle: W} at the library's 100 Hz samples; they
    sum to result["metabolic"]), "joint_strides" and "joints" ({joint:
    {"work_pos_j", "work_neg_j", "work_net_j", "power_max_w",
    "power_min_w"}}, means per analysed stride). Steps the run from Python:
    about a second for 4 simulated seconds."""
    model_used = model if model is not None else Model()
    sim = Sim(params, env, model)
    consts = _met_constants(model_used)
    body = model_used.body_mass()
    incline = env.incline if env is not None else 0.0
    ct, st = math.cos(incline), math.sin(incline)
    skip = 2
    met = [0.0] * NMUSCLE
    nsample = stride_n = strides_n = 0
    stride_met = strides_met = 0.0
    jopen, jn = False, 0
    jpos, jneg, jmax, jmin = [0.0] * 6, [0.0] * 6, [0.0] * 6, [0.0] * 6
    spos, sneg, smax, smin = [0.0] * 6, [0.0] * 6, [0.0] * 6, [0.0] * 6
    t_prev = None
    p_prev = [0.0] * 6
    n_hs = seen = nstr = 0
    slen = stime = 0.0
    x_prev = t_hs = 0.0
    r = Result()

    def samples():
        nonlocal nsample, stride_met, stride_n
        while True:
            ts = nsample / 100.0
            if ts > sim.time:
                return
            f = Frame()
            if lib.gait_sim_frame_at(sim._buf, ts, ctypes.byref(f)) != 0:
                return
            fd = _dict(f)
            for i, w in enumerate(muscle_metabolic(fd, constants=consts)):
                met[i] += w
            stride_met += f.metabolic
            stride_n += 1
            nsample += 1

    while sim.step():
        samples()
        f = sim.frame()
        pw = joint_power(f)
        if jopen and t_prev is not None and f["t"] > t_prev:
            dt = f["t"] - t_prev
            for j in range(6):
                a, b = p_prev[j], pw[j]
                jpos[j] += 0.5 * dt * (max(a, 0.0) + max(b, 0.0))
                jneg[j] += 0.5 * dt * (min(a, 0.0) + min(b, 0.0))
        if jopen:
            for j in range(6):
                jmax[j] = max(jmax[j], pw[j])
                jmin[j] = min(jmin[j], pw[j])
        p_prev, t_prev = pw, f["t"]
        lib.gait_sim_result(sim._buf, ctypes.byref(r))
        if r.heel_strikes_leg[0] != seen:
            analysed = n_hs > skip
            if jopen and analysed:
                for j in range(6):
                    spos[j] += jpos[j]
                    sneg[j] += jneg[j]
                    smax[j] += jmax[j]
                    smin[j] += jmin[j]
                jn += 1
            jopen = True
            jpos, jneg = [0.0] * 6, [0.0] * 6
            jmax, jmin = list(pw), list(pw)
            if analysed:
                strides_met += stride_met
                strides_n += stride_n
            stride_met, stride_n = 0.0, 0
            x = f["com"][0] * ct + f["com"][1] * st
            if analysed:
                slen += x - x_prev
                stime += f["t"] - t_hs
                nstr += 1
            x_prev, t_hs = x, f["t"]
            n_hs += 1
        seen = r.heel_strikes_leg[0]
    samples()
    res = sim.result()
    basal = BASAL_W_PER_KG * body

    def cot(power, speed):
        return power / (body * speed) if speed is not None and speed > 0.0 and body > 0.0 else None
    v = slen / stime if nstr > 0 and stime > 0.0 else None
    ms = strides_met / strides_n if strides_n > 0 else None
    return {
        "result": res, "body_mass_kg": body, "basal_w": basal,
        "cot_j_per_kg_m": cot(res["metabolic"], res["speed"]),
        "cot_basal_j_per_kg_m": cot(res["metabolic"] + basal, res["speed"]),
        "strides": nstr, "strides_speed": v, "strides_metabolic_w": ms,
        "cot_strides_j_per_kg_m": cot(ms, v) if ms is not None else None,
        "cot_basal_strides_j_per_kg_m": cot(ms + basal, v) if ms is not None else None,
        "muscle_samples": nsample,
        "muscle_metabolic_w": {m: (met[i] / nsample if nsample else None) for i, m in enumerate(MUSCLES)},
        "joint_strides": jn,
        "joints": {JOINTS[j]: ({"work_pos_j": spos[j] / jn, "work_neg_j": sneg[j] / jn,
                                "work_net_j": (spos[j] + sneg[j]) / jn, "power_max_w": smax[j] / jn,
                                "power_min_w": smin[j] / jn} if jn else None) for j in range(6)},
    }


def frames_to_arrays(frames):
    """{field: array} from a list of frame dicts: NumPy arrays if NumPy is
    installed, else lists (one entry per frame)."""
    out = {k: [f[k] for f in frames] for k in (frames[0] if frames else {})}
    try:
        import numpy
    except ImportError:
        return out
    return {k: numpy.asarray(v) for k, v in out.items()}


# Strides left out at the start of a run, as the tools do (GC_SKIP_STRIDES of
# examples/gaitcycle.h: the start transient, model.md sec. 12; the library
# does not export it, tests/test_python.py checks this against that header).
STRIDES_SKIPPED = 2


def gait_cycles(frames, key, index=None, points=101, skip=STRIDES_SKIPPED):
    """Mean gait cycle of frames[key][index] from right heel strike to right
    heel strike (the first `skip` strides left out: by default the tools'
    STRIDES_SKIPPED, so the mean is over the strides gait report analyses),
    resampled to `points`.
    Returns (percent, mean, per-stride curves) as lists."""
    strikes = [i for i in range(1, len(frames))
               if frames[i]["mode"][0] == MODE_STANCE and frames[i - 1]["mode"][0] != MODE_STANCE]
    curves = []
    for a, b in zip(strikes[skip:], strikes[skip + 1:]):
        t = [frames[i]["t"] for i in range(a, b + 1)]
        v = [frames[i][key] if index is None else frames[i][key][index] for i in range(a, b + 1)]
        curve, j = [], 0
        for k in range(points):
            tk = t[0] + (t[-1] - t[0]) * k / (points - 1)
            while j + 1 < len(t) - 1 and t[j + 1] < tk:
                j += 1
            w = 0.0 if t[j + 1] == t[j] else (tk - t[j]) / (t[j + 1] - t[j])
            curve.append(v[j] + min(max(w, 0.0), 1.0) * (v[j + 1] - v[j]))
        curves.append(curve)
    mean = [sum(c[k] for c in curves) / len(curves) for k in range(points)] if curves else []
    return [100.0 * k / (points - 1) for k in range(points)], mean, curves


DEG = 180.0 / math.pi
