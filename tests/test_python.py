"""test_python.py BUILD - the ctypes module (examples/python/gait.py): struct
sizes against the C compiler's (`BUILD/gait version`), the objective's bits
against the command-line tool, the step API against gait_eval, the model as
data (gait.Model: the golden bits, the text round trip against `gait model
--show`, edits, named errors), bad input, and the NumPy path where NumPy
exists. Prints "N passed, N failed"."""
import json
import math
import os
import subprocess
import sys

build = sys.argv[1] if len(sys.argv) > 1 else "build"
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "python"))
import gait  # noqa: E402

passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL test_python: " + what)


def tool(*args):
    return subprocess.run([os.path.join(build, "gait")] + list(args), capture_output=True, text=True)


# the ctypes structs have the C layout's sizes, the sim buffer is big enough
out = tool("version").stdout
sizes = dict((k, int(v)) for k, v in
             (item.split() for item in out.split("sizeof ", 1)[1].split(", ")))
import ctypes  # noqa: E402
check(sizes["gait_env"] == ctypes.sizeof(gait.Env), "sizeof gait_env %d" % sizes["gait_env"])
check(sizes["gait_result"] == ctypes.sizeof(gait.Result), "sizeof gait_result")
check(sizes["gait_frame"] == ctypes.sizeof(gait.Frame), "sizeof gait_frame")
check(sizes["gait_sim"] <= gait.SIM_BYTES, "gait_sim fits the buffer")
# gait_model holds a gait_spec, so this bounds sizeof(gait_spec) from above
check(sizes["gait_model"] <= gait.SPEC_BYTES, "gait_spec fits the model buffer")
check(gait.version() in out, "version " + gait.version())

# the design vector and presets
names = gait.param_names()
check(len(names) == 74 and len(set(names)) == 74, "74 unique parameter names")
p = gait.default_params()
check(len(p) == 74 and all(math.isfinite(x) for x in p), "default params")
check(gait.parse_params("%s 0.0375\n" % names[3])[3] == 0.0375, "parse_params")
try:
    gait.parse_params("no_such_name 1\n")
    check(False, "parse error raises")
except gait.GaitError as e:
    check(e.status == -7, "parse error is GAIT_EPARSE")
# parse errors say what is wrong, with the line and the word (gait_params_parse_why)
for text, line, msg in (("%s 1\nno_such_name 1\n" % names[3], 2, "unknown design variable 'no_such_name'"),
                        ("%s 1,25\n" % names[3], 1, "'1,25' is not a number (use '.' as the decimal point)"),
                        ("%s nan\n" % names[3], 1, "'nan' is not finite"),
                        ("%s 1e400\n" % names[3], 1, "value 1e400 out of range"),
                        ("%s 1 x\n" % names[3], 1, "trailing text after the value: 'x'"),
                        ("%s 1\x01\n" % names[3], 1, "a NUL or control byte")):
    try:
        gait.parse_params(text)
        check(False, "parse error raises: %r" % text)
    except gait.ParseError as e:
        check(e.status == -7 and e.line == line and str(e).startswith("line %d: %s" % (line, msg)),
              "parse error %r: %s (line %d, reason %r)" % (text, e, e.line, e.reason))
# an invalid environment is named with its value and range, as the tools name it
try:
    gait.evaluate(env=gait.env(duration=5000.0))
    check(False, "an invalid environment raises")
except gait.GaitError as e:
    check(e.status == -1 and "duration = 5000 is outside (0, 3600] s" in str(e),
          "invalid environment named: %s" % e)
check(any(n == "level" for n, _ in gait.presets()), "the level preset")
pl, el, ml = gait.preset("level")
check(pl == p and el.duration == 10.0 and ml == gait.Model(), "level = the default gait, model.md's model")

# evaluate: the same bits as `gait eval --json` (both through gait_eval)
e = gait.env(duration=1.0)
r = gait.evaluate(p, e)
j = json.loads(tool("eval", "--duration", "1", "--json").stdout)
check(r["objective"].hex() == float(j["objective"]).hex(),
      "objective %r vs the tool's %r" % (r["objective"], j["objective"]))
check(r["end"] == "time" and r["heel_strikes"] == j["heel_strikes_right"] + j["heel_strikes_left"],
      "end and heel strikes")
rl = gait.evaluate(p, gait.env(duration=1.0, load=24.0, incline=0.0873))
check(rl["objective"] != r["objective"], "the environment is used")

# the step API gives gait_eval's result
sim = gait.Sim(p, e)
frames = list(sim.frames())
res = sim.result()
check(sim.done and res["objective"] == r["objective"], "step API = gait_eval")
check(len(frames) == res["steps"] + 1, "a frame per step (%d, %d steps)" % (len(frames), res["steps"]))
check(all(b["t"] > a["t"] for a, b in zip(frames, frames[1:])), "time increases")
f = frames[-1]
check(len(f["q"]) == 9 and len(f["muscle_force"]) == 16 and len(f["grf"]) == 2, "frame fields")
check(abs(f["t"] - 1.0) < 1e-12, "ends at the duration")

# advancing in the host's time: 1 ms steps, frames at exact times, the same bits
sim = gait.Sim(p, e)
times = [k / 1000.0 for k in range(1, 1001)]
ok = True
for t in times:
    sim.advance(t)
    ok = ok and sim.frame_at(t)["t"] == t
check(ok and sim.done and sim.result()["objective"] == r["objective"], "advance = gait_eval")
try:
    sim.advance(0.5)
    check(False, "advancing backwards raises")
except gait.GaitError as err:
    check(err.status == -8, "advancing backwards is GAIT_ETIME")
# a budget stop is a result, not an exception, and not a fall
rb = gait.evaluate(p, gait.env(duration=1.0, max_evals=3000))
check(rb["end"] == "budget" and rb["end_status"] == -3 and rb["t_fall"] == rb["t_end"] < 1.0,
      "a budget stop: %s %d" % (rb["end"], rb["end_status"]))

# bad input
try:
    gait.evaluate([float("nan")] * 74)
    check(False, "NaN parameters raise")
except gait.GaitError as err:
    check(err.status == -1, "NaN parameters are GAIT_EINVAL")
try:
    gait.Sim(p, gait.env(incline=2.0))
    check(False, "a bad environment raises")
except gait.GaitError as err:
    check(err.status == -1, "a bad environment is GAIT_EINVAL")
try:
    gait.evaluate([0.0] * 3)
    check(False, "a short vector raises")
except ValueError:
    check(True, "")

# the model as data (gait.Model over gait_spec)
golden = None
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "golden.h")) as fh:
    for ln in fh:
        if ln.startswith("#define GOLDEN_DEFAULT_OBJECTIVE"):
            golden = float.fromhex(ln.split()[2])
m = gait.Model()
check(m.invalid() is None and m.check() is m, "the default model is valid")
rm = gait.evaluate(model=m)
check(golden is not None and rm["objective"].hex() == golden.hex(),
      "the default model gives the golden objective: %r vs %r" % (rm["objective"], golden))
show = [ln for ln in tool("model", "--show").stdout.splitlines(True) if not ln.startswith("#")]
check(m.text() == "".join(show), "Model().text() = gait model --show (without its comment line)")
check(len(m.names()) == 284 and m.get("mtu.SOL.fmax") == 4000.0 and
      m.get("mtu.SOL.lever0.joint") == 2 and isinstance(m.get("mtu.SOL.lever0.joint"), int),
      "284 fields, get")
t = m.text()
check(gait.Model.from_text(t).text() == t and gait.Model.from_text(t) == m, "text round trip")
check(gait.Model.from_text("").text() == t and gait.Model.from_text(t.encode()) == m,
      "an empty text is the default; bytes too")
# a model whose every number is off model.md's still round-trips to the byte
odd = gait.Model()
odd.set("body.trunk.mass", 53.5 + 1.0 / 3.0)
odd.set("mtu.SOL.lever0.phi_ref", 80.1)
check(gait.Model.from_text(odd.text()).text() == odd.text() and
      gait.Model.from_text(odd.text()).get("body.trunk.mass") == 53.5 + 1.0 / 3.0,
      "round trip of edited values")
path = os.path.join(build, "tmp", "test_python_model.txt")
os.makedirs(os.path.dirname(path), exist_ok=True)
with open(path, "w") as fh:
    fh.write("# a weaker soleus\nmtu.SOL.fmax 1600\n")
weak = gait.Model.from_file(path)
os.remove(path)
check(weak.get("mtu.SOL.fmax") == 1600.0 and gait.Model().get("mtu.SOL.fmax") == 4000.0,
      "from_file over the default")
e1 = gait.env(duration=1.0)
rw = gait.evaluate(p, e1, model=weak)
jw = json.loads(subprocess.run([os.path.join(build, "gait"), "eval", "--duration", "1", "--json",
                                 "--model", "-"], input="mtu.SOL.fmax 1600\n", capture_output=True,
                                text=True).stdout)
check(rw["objective"] != r["objective"] and rw["objective"].hex() == float(jw["objective"]).hex(),
      "a weaker soleus changes the result, as gait eval --model: %r %r" % (rw["objective"], jw["objective"]))
set_m = gait.Model().set("mtu.SOL.fmax", 1600)
check(set_m == weak and gait.evaluate(p, e1, model=set_m)["objective"] == rw["objective"],
      "set() = the file")
simw = gait.Sim(p, e1, model=weak)
while simw.step():
    pass
check(simw.result()["objective"] == rw["objective"], "Sim(model=) = evaluate(model=)")
check(gait.evaluate(p, e1, model=gait.Model())["objective"] == r["objective"],
      "model=Model() = no model")
# parse errors name the line and the reason, and leave the model as it was
for text, line, msg in (("# c\nmtu.SOL.fmax 1600\nnope 1\n", 3, "unknown model field 'nope'"),
                        ("mtu.SOL.fmax 1,5\n", 1, "'1,5' is not a number (use '.' as the decimal point)"),
                        ("mtu.SOL.fmax nan\n", 1, "'nan' is not finite (nan and inf are not values)"),
                        ("mtu.SOL.fmax 1e400\n", 1, "value 1e400 out of range (beyond the largest double"),
                        ("\nmtu.SOL.fmax 1 x\n", 2, "trailing text after the value: 'x'"),
                        ("mtu.SOL.lever0.joint 1.5\n", 1, "'1.5' is not an integer"),
                        ("mtu.SOL.fmax\n", 1, "no value after 'mtu.SOL.fmax'")):
    try:
        gait.Model.from_text(text)
        check(False, "model parse error raises: %r" % text)
    except gait.ParseError as err:
        check(err.status == -7 and err.line == line and str(err).startswith("line %d: %s" % (line, msg))
              and err.reason, "model parse error %r: %s (line %d, reason %r)" % (text, err, err.line, err.reason))
kept = gait.Model().set("mtu.SOL.fmax", 1600)
try:
    kept.set("mtu.SOL.fmax", float("inf"))
    check(False, "an infinite value raises")
except gait.ParseError:
    check(kept.get("mtu.SOL.fmax") == 1600.0, "a refused set leaves the model as it was")
try:
    kept.set("no.such.field", 1)
    check(False, "an unknown field raises")
except gait.ParseError as err:
    check("unknown model field 'no.such.field'" in str(err), "set: unknown field named: %s" % err)
# an out-of-range field is named with its range, by check() and by every run
bad = gait.Model().set("mtu.SOL.fmax", -5)
check(bad.invalid() == ("mtu.SOL.fmax", "(0, 1e5] N"), "invalid(): %r" % (bad.invalid(),))
for what, call in (("check", bad.check), ("evaluate", lambda: gait.evaluate(p, e1, model=bad)),
                   ("Sim", lambda: gait.Sim(p, e1, model=bad))):
    try:
        call()
        check(False, "an out-of-range field raises (%s)" % what)
    except gait.ModelError as err:
        check(err.status == -1 and err.field == "mtu.SOL.fmax" and
              str(err) == "model field mtu.SOL.fmax out of range (allowed: (0, 1e5] N)",
              "out-of-range field named (%s): %s" % (what, err))
bad2 = gait.Model().set("exo_onset", 0.5).set("exo_peak_time", 0.3)
check(bad2.invalid() is not None and bad2.invalid()[0].startswith("exo_"),
      "a cross-field constraint: %r" % (bad2.invalid(),))
try:
    gait.evaluate(p, e1, model="mtu.SOL.fmax 1600")
    check(False, "model= takes a Model")
except TypeError:
    check(True, "")

# a preset's model (gait_preset_spec): model.md's for the paper's presets,
# its own for a deficit preset, and evaluating with it is the preset's run
check(gait.preset_model("level") == gait.Model(), "level's model is model.md's")
try:
    gait.preset_model("no such preset")
    check(False, "preset_model: unknown name")
except KeyError:
    check(True, "")
for name, _ in gait.presets():
    pm = gait.preset_model(name)
    check(pm.invalid() is None, "preset %s: its model is valid" % name)
    if name.startswith("weak"):
        check(pm.get("mtu.SOL.fmax") < 4000.0 and pm.get("mtu.GAS.fmax") < 1500.0,
              "preset %s: SOL and GAS weakened" % name)

# a preset brings its model (issue 34): evaluate(*preset(name)) is `gait eval
# --preset NAME` to the bit, for a deficit preset (its SOL and GAS) and a
# version-1 preset (its foot); under model.md's they are other gaits
for name in ("weak60", "contract40"):
    pr = gait.preset(name)
    rp = gait.evaluate(*gait.preset(name))
    jp = json.loads(tool("eval", "--preset", name, "--json").stdout)
    check(rp["objective"].hex() == float(jp["objective"]).hex() and rp["end"] == jp["end"] == "time",
          "evaluate(*preset(%r)) = gait eval --preset %s: %r %s vs %r %s"
          % (name, name, rp["objective"], rp["end"], jp["objective"], jp["end"]))
    check(pr.model == gait.preset_model(name) and pr.model != gait.Model(), "preset(%r).model" % name)
    # its vector without a model is refused (model.md's would run another gait), in both APIs
    for what, call in (("evaluate", lambda: gait.evaluate(pr.params, pr.env)),
                       ("Sim", lambda: gait.Sim(pr.params, pr.env)),
                       ("evaluate_many", lambda: gait.evaluate_many([pr.params], env=pr.env))):
        try:
            call()
            check(False, "preset %s's vector without its model raises (%s)" % (name, what))
        except gait.PresetModelError as err:
            check(err.preset == name and err.status == -1 and "gait.preset_model('%s')" % name in str(err),
                  "refused with the preset named (%s): %s" % (what, err))
    e1m = gait.env(duration=1.0, incline=pr.env.incline, load=pr.env.load)
    r_md = gait.evaluate(pr.params, e1m, model=gait.Model())  # on purpose: model.md's
    r_own = gait.evaluate(pr.params, e1m, model=pr.model)
    check(r_md["objective"] != r_own["objective"], "%s: model=Model() runs model.md's on purpose" % name)
try:
    pv, ev = gait.preset("weak60")
    check(False, "two-value unpacking of a preset raises")
except ValueError:
    check(True, "")
check(gait.evaluate(*gait.preset("level"))["objective"].hex() == golden.hex(), "evaluate(*preset('level'))")
# Sim(*preset) runs the same as evaluate(*preset)
pw = gait.preset("weak60")
pw.env.duration = 1.0
simp = gait.Sim(*pw)
while simp.step():
    pass
rw1 = gait.evaluate(*pw)
jw1 = json.loads(tool("eval", "--preset", "weak60", "--duration", "1", "--json").stdout)
check(simp.result()["objective"] == rw1["objective"] and rw1["objective"].hex() == float(jw1["objective"]).hex(),
      "Sim(*preset) = evaluate(*preset) = gait eval --preset weak60 --duration 1")

# evaluate_many: in threads, in order, each the same bits as evaluate(), a
# preset's tuple with its own env and model, a vector with the call's
pl8 = gait.preset("incline10")
pl8.env.duration = 1.0
e1 = gait.env(duration=1.0)
jobs = [pw, pl8, p, (p, gait.env(duration=1.0, load=24.0, incline=0.0873))]
serial = [gait.evaluate(*pw), gait.evaluate(*pl8), gait.evaluate(p, e1),
          gait.evaluate(p, gait.env(duration=1.0, load=24.0, incline=0.0873))]
for th in (1, 2, 3):
    many = gait.evaluate_many(jobs, env=e1, threads=th)
    check(len(many) == 4 and all(a == b for a, b in zip(many, serial)),
          "evaluate_many(threads=%d) = evaluate, in order: %r" % (th, [m["objective"] for m in many]))
many = gait.evaluate_many(list(reversed(jobs)), env=e1, threads=2)
check([m["objective"] for m in many] == [m["objective"] for m in reversed(serial)], "evaluate_many keeps the order")
check(many[-1]["objective"].hex() == float(jw1["objective"]).hex(), "evaluate_many: the preset's model")
check(gait.evaluate_many([], threads=2) == [], "evaluate_many of nothing")
for bad_threads in (0, -1, 1.5, True):
    try:
        gait.evaluate_many([p], threads=bad_threads)
        check(False, "threads=%r raises" % (bad_threads,))
    except ValueError:
        check(True, "")
try:
    gait.evaluate_many([p, (p, gait.env(duration=5000.0))], threads=2)
    check(False, "an invalid job raises")
except gait.GaitError as err:
    check("duration = 5000" in str(err), "evaluate_many names the invalid environment: %s" % err)

# the measures papers report (issue 34): gait.measures() is `gait eval --json`'s,
# computed again here in Python from the frames (the same bits: two
# implementations of examples/measures.h's rules that must agree)
e4 = gait.env(duration=4.0)
ms = gait.measures(p, e4)
j4 = json.loads(tool("eval", "--duration", "4", "--json").stdout)
keys = ("body_mass_kg", "basal_w", "cot_j_per_kg_m", "cot_basal_j_per_kg_m", "strides_speed",
        "strides_metabolic_w", "cot_strides_j_per_kg_m", "cot_basal_strides_j_per_kg_m", "muscle_samples",
        "joint_strides")
check(all(ms[k] == j4[k] for k in keys), "measures() = gait eval --json: %s"
      % [(k, ms[k], j4[k]) for k in keys if ms[k] != j4[k]])
check(ms["muscle_metabolic_w"] == j4["muscle_metabolic_w"] and ms["joints"] == j4["joints"],
      "measures(): per-muscle power and joint work = gait eval --json")
check(ms["result"]["objective"].hex() == float(j4["objective"]).hex(), "measures() runs the same gait")
tot = sum(ms["muscle_metabolic_w"].values())
check(abs(tot - ms["result"]["metabolic"]) < 1e-9 * ms["result"]["metabolic"],
      "per-muscle power sums to the library's metabolic mean: %r vs %r" % (tot, ms["result"]["metabolic"]))
fr = frames[len(frames) // 2]
mm = gait.muscle_metabolic(fr)
check(len(mm) == 16 and abs(sum(mm) - fr["metabolic"]) < 1e-9 * fr["metabolic"],
      "muscle_metabolic(frame) sums to frame['metabolic']: %r vs %r" % (sum(mm), fr["metabolic"]))
weak_m = gait.preset_model("weak60")
mw = gait.muscle_metabolic(fr, weak_m)
check(mw[gait.MUSCLES.index("SOL_r")] != mm[gait.MUSCLES.index("SOL_r")] and
      mw[gait.MUSCLES.index("VAS_r")] == mm[gait.MUSCLES.index("VAS_r")],
      "muscle_metabolic uses the model's muscles (a weaker SOL, the same VAS)")
check(gait.joint_power(fr)[2] == fr["moment"][2] * -fr["qd"][gait.COORDS.index("ankle_r")],
      "joint_power: the ankle's plantarflexor moment times its plantarflexion rate")
# an independent path: the joint work integrated from `gait simulate --csv`'s
# power columns at 2 kHz over the same strides (heel strikes from mode_r)
csvp = os.path.join(build, "tmp", "test_python_power.csv")
tool("simulate", "--duration", "4", "--rate", "2000", "--csv", csvp, "--quiet")
with open(csvp) as fh:
    rows = [ln.rstrip("\n").split(",") for ln in fh if not ln.startswith("#")]
os.remove(csvp)
col = {n: i for i, n in enumerate(rows[0])}
data = [[float(x) for x in r] for r in rows[2:]]
t_c, mode_c = col["time"], col["mode_r"]
hs = [k for k in range(1, len(data)) if data[k][mode_c] == 0 and data[k - 1][mode_c] != 0]
ok = len(hs) >= 5
for jn, name in enumerate(gait.JOINTS):
    c = col["power_" + name]
    pos = neg = 0.0
    for k in range(hs[2] + 1, hs[4] + 1) if ok else []:
        dt = data[k][t_c] - data[k - 1][t_c]
        a, b = data[k - 1][c], data[k][c]
        pos += 0.5 * dt * (max(a, 0) + max(b, 0))
        neg += 0.5 * dt * (min(a, 0) + min(b, 0))
    want = ms["joints"][name]
    ok = ok and abs(pos / 2 - want["work_pos_j"]) < 0.01 * abs(want["work_pos_j"]) + 0.05 and \
        abs(neg / 2 - want["work_neg_j"]) < 0.01 * abs(want["work_neg_j"]) + 0.05
check(ok and ms["joint_strides"] == 2, "joint work per stride = the CSV's power integrated over strides 3-4")

# every key of a result and a frame is documented with its unit
check(set(r) == set(gait.RESULT_KEYS) and all(len(v) == 2 and v[0] for v in gait.RESULT_KEYS.values()),
      "RESULT_KEYS documents every result key: %s" % sorted(set(r) ^ set(gait.RESULT_KEYS)))
check(set(frames[0]) == set(gait.FRAME_KEYS), "FRAME_KEYS documents every frame key: %s"
      % sorted(set(frames[0]) ^ set(gait.FRAME_KEYS)))
check(gait.Model().body_mass() == 80.0 and gait.Model().set("body.trunk.mass", 63.5).body_mass() == 90.0,
      "Model.body_mass")

# terrain (docs/terrain.md): the layout, the same bits as the tool, named errors
check(ctypes.sizeof(gait.Terrain) * 1 < ctypes.sizeof(gait.Env), "Env holds a Terrain")
e_t = gait.env(duration=3.0, terrain="step:0@1.5")
check(e_t.terrain.kind == gait.TERRAIN_POINTS and e_t.terrain.count == 2, "terrain('step:0@1.5')")
check(gait.evaluate(env=e_t)["objective"] == gait.evaluate(env=gait.env(duration=3.0))["objective"],
      "a step of 0: the level bits")
rt = gait.evaluate(env=gait.env(terrain="step:-0.1@5"))
jt = json.loads(tool("eval", "--terrain", "step:-0.1@5", "--json").stdout)
check(rt["objective"].hex() == float(jt["objective"]).hex() and rt["end"] == "fall",
      "a 10 cm step-down: the tool's bits, a fall")
with open(os.path.join(build, "tmp_terrain.txt"), "w") as tf:
    tf.write("0 0\n1 0.02\n0.5 0\n")
try:
    gait.terrain("file:" + os.path.join(build, "tmp_terrain.txt"))
    check(False, "an unsorted terrain file raises")
except gait.TerrainError as err:
    check(err.line == 3 and err.reason.startswith("x not above") and "tmp_terrain.txt:3:" in str(err),
          "TerrainError: the file, the line and the reason: %s" % err)
os.remove(os.path.join(build, "tmp_terrain.txt"))
for bad in ("step:1", "rough:0.1:0:3", "hills"):
    try:
        gait.terrain(bad)
        check(False, "terrain(%r) raises" % bad)
    except gait.TerrainError as err:
        check(err.line == 0 and err.reason, "TerrainError for %r: %s" % (bad, err))
h, sl = gait.terrain_height(gait.terrain_points("0 0\n2 0.05\n"), 0.5)
check(abs(h - 0.0125) < 1e-15 and abs(sl - 0.025) < 1e-15, "terrain_height between points")
bad_env = gait.env(terrain="step:-0.1@5")
bad_env.terrain.x[1] = 4.0
try:
    gait.evaluate(env=bad_env)
    check(False, "an invalid terrain raises")
except gait.GaitError as err:
    check("terrain.x[1] = 4 is outside" in str(err), "the invalid terrain field is named: %s" % err)

# lists, or NumPy arrays when NumPy is installed
arr = gait.frames_to_arrays(frames)
try:
    import numpy
    check(isinstance(arr["q"], numpy.ndarray) and arr["q"].shape == (len(frames), 9), "NumPy arrays")
except ImportError:
    check(isinstance(arr["q"], list) and len(arr["q"]) == len(frames), "lists without NumPy")

# the mean gait cycle over the strides the tools analyse: the skip is
# gaitcycle.h's, and the example plot averages as many strides as gait-walk
src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
with open(os.path.join(src, "examples", "gaitcycle.h")) as f:
    skip_c = [int(line.split()[2]) for line in f if line.startswith("#define GC_SKIP_STRIDES ")]
check(skip_c == [gait.STRIDES_SKIPPED], "STRIDES_SKIPPED %d is gaitcycle.h's GC_SKIP_STRIDES %s"
      % (gait.STRIDES_SKIPPED, skip_c))
walk_out = subprocess.run([os.path.join(build, "walk"), "--csv", os.devnull, "--svg", os.devnull],
                          capture_output=True, text=True).stdout
walk_n = [line.split("n = ")[1].split(";")[0] for line in walk_out.splitlines() if "(strides " in line and "n = " in line]
plot = subprocess.run([sys.executable, os.path.join(src, "examples", "python", "plot_gait_cycle.py"),
                       "--out", os.devnull], capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
plot_n = [line.split()[2] for line in plot.stdout.splitlines() if line.startswith("mean of ")]
check(len(walk_n) == 1 and plot_n == walk_n, "the example averages gait-walk's strides: %s against %s"
      % (plot_n, walk_n))

print("test_python: %d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
