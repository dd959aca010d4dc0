#!/usr/bin/env python3
"""test_opensim.py BUILD - the OpenSim round trip (issue 34),
checked by a reader that shares no code with the writers
(examples/gait_osim.h, examples/gait_export.h).

It runs `BUILD/gait simulate` on the shipped level gait and reads back
what it wrote: the motion (.mot), the ground reaction forces (.mot), their
ExternalLoads (.xml) and the model (.osim), plus `gait model --show` (the
model's own text form) and the CSV's joint moments (the library's). Then:

1. structure: the storage headers (version=1, nRows, nColumns, inDegrees,
   endheader, the declared shape), the XML trees (element names, sockets that
   resolve, units), every body's mass / COM / inertia and every joint
   offset against `gait model --show`, the 16 muscles' parameters, the
   external forces' bodies and columns;
2. inverse dynamics: the bodies' poses from the .osim's joints and the .mot's
   coordinates, their accelerations by central second differences, and a
   planar Newton-Euler pass from the feet up with the exported forces give
   the generalized force of every coordinate; the six joint moments must
   match the library's over one stride, and the pelvis residuals vanish;
3. mutations: the same pass with the force's point of application moved 1 cm,
   the horizontal force's sign flipped, the pelvis height offset by
   gait10dof18musc's 0.0661 m, or a moment's sign convention flipped must
   fail the same test, so that the test can tell;
4. the muscle paths' moment arms (-dL/dq of the .osim's path geometry)
   against model.md's levers over the stride: reported (the path is an
   approximation, docs/opensim.md), with the sign required to agree.

Only the standard library (no numpy). Exit 0 when every check passes.
"""
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

FAILS = []


def check(cond, what):
    if not cond:
        FAILS.append(what)
        print("FAIL test_opensim: " + what)
    return cond


# ----------------------------------------------------------- file readers

def read_storage(path):
    """An OpenSim storage file (version 1): header dict, labels, rows."""
    with open(path) as f:
        lines = f.read().split("\n")
    head = {}
    name = lines[0]
    i = 1
    while i < len(lines) and lines[i].strip() != "endheader":
        k, sep, v = lines[i].partition("=")
        check(sep == "=", "%s: header line %r is not key=value" % (path, lines[i]))
        head[k.strip()] = v.strip()
        i += 1
    check(i < len(lines), "%s: no endheader" % path)
    labels = lines[i + 1].split("\t")
    rows = [[float(x) for x in ln.split("\t")] for ln in lines[i + 2:] if ln.strip()]
    check(head.get("version") == "1", "%s: version=%s, not 1" % (path, head.get("version")))
    check(int(head["nRows"]) == len(rows), "%s: nRows %s, %d rows" % (path, head["nRows"], len(rows)))
    check(int(head["nColumns"]) == len(labels), "%s: nColumns %s, %d labels" % (path, head["nColumns"], len(labels)))
    check(all(len(r) == len(labels) for r in rows), "%s: a row's length is not nColumns" % path)
    check(labels[0] == "time", "%s: the first label is %r" % (path, labels[0]))
    check(all(rows[k + 1][0] > rows[k][0] for k in range(len(rows) - 1)), "%s: time does not increase" % path)
    cols = {lab: [r[j] for r in rows] for j, lab in enumerate(labels)}
    return name, head, labels, cols


def read_csv(path):
    """gait simulate's CSV: a comment line, names, units, rows."""
    with open(path) as f:
        lines = [ln for ln in f.read().split("\n") if ln.strip()]
    check(lines[0].startswith("#"), "%s: no comment line" % path)
    names, units = lines[1].split(","), lines[2].split(",")
    rows = [[float(x) for x in ln.split(",")] for ln in lines[3:]]
    return {n: [r[j] for r in rows] for j, n in enumerate(names)}, dict(zip(names, units))


def read_spec(text):
    spec = {}
    for ln in text.split("\n"):
        ln = ln.strip()
        if ln and not ln.startswith("#"):
            k, v = ln.split()
            spec[k] = float(v)
    return spec


def parse_xml(path):
    # OpenSim's own element names (HuntCrossleyForce::ContactParameters) are
    # XML 1.0 names but not namespace-well-formed, which expat's namespace
    # mode (ElementTree) rejects: read them with the colons renamed
    with open(path) as f:
        text = f.read()
    return ET.fromstring(text.replace("::", "__"))


def vec(text):
    return [float(x) for x in text.split()]


# ------------------------------------------------------------ the .osim

class Model:
    """The planar tree of an .osim: bodies and joints, as OpenSim reads them."""

    def __init__(self, root):
        model = root.find("Model")
        self.model = model
        self.gravity = vec(model.findtext("gravity"))
        self.bodies = {}
        for b in model.find("BodySet/objects"):
            check(b.tag == "Body", "BodySet holds a %s" % b.tag)
            I = vec(b.findtext("inertia"))
            self.bodies[b.get("name")] = dict(mass=float(b.findtext("mass")), com=vec(b.findtext("mass_center")),
                                              inertia=I)
        self.joints = []   # in file order; parents first is required below
        self.coord_kind = {}
        seen = {"ground"}
        for j in model.find("JointSet/objects"):
            frames = {}
            for fr in j.find("frames"):
                check(fr.tag == "PhysicalOffsetFrame", "joint %s: frame %s" % (j.get("name"), fr.tag))
                check(vec(fr.findtext("orientation")) == [0, 0, 0],
                      "joint %s frame %s: a rotated offset frame (this reader expects none)" % (j.get("name"), fr.get("name")))
                sp = fr.findtext("socket_parent")
                body = "ground" if sp == "/ground" else sp.replace("/bodyset/", "")
                frames[fr.get("name")] = (body, vec(fr.findtext("translation")))
            pf, cf = frames[j.findtext("socket_parent_frame")], frames[j.findtext("socket_child_frame")]
            coords = [c.get("name") for c in j.find("coordinates")]
            ranges = {c.get("name"): vec(c.findtext("range")) for c in j.find("coordinates")}
            if j.tag == "PlanarJoint":
                check(len(coords) == 3, "PlanarJoint %s: %d coordinates" % (j.get("name"), len(coords)))
                kinds = ["rot", "trans", "trans"]
            else:
                check(j.tag == "PinJoint", "joint %s is a %s" % (j.get("name"), j.tag))
                kinds = ["rot"]
            for c, k in zip(coords, kinds):
                self.coord_kind[c] = k
            check(pf[0] in seen, "joint %s: parent %s comes after its child" % (j.get("name"), pf[0]))
            check(cf[0] in self.bodies, "joint %s: child %s is not a body" % (j.get("name"), cf[0]))
            seen.add(cf[0])
            self.joints.append(dict(name=j.get("name"), type=j.tag, parent=pf[0], child=cf[0], pt=pf[1], ct=cf[1],
                                    coords=coords, ranges=ranges))

    def poses(self, q):
        """Body angle and origin (world x, y) for the coordinate values q."""
        ang, org, jpt = {"ground": 0.0}, {"ground": (0.0, 0.0)}, {}
        for j in self.joints:
            a, o = ang[j["parent"]], org[j["parent"]]
            c, s = math.cos(a), math.sin(a)
            # the joint's parent frame origin in ground
            px = o[0] + c * j["pt"][0] - s * j["pt"][1]
            py = o[1] + s * j["pt"][0] + c * j["pt"][1]
            if j["type"] == "PlanarJoint":
                rz, tx, ty = (q[n] for n in j["coords"])
                px, py = px + c * tx - s * ty, py + s * tx + c * ty  # translation in the parent frame
                b = a + rz
            else:
                b = a + q[j["coords"][0]]
            cb, sb = math.cos(b), math.sin(b)
            ang[j["child"]] = b
            org[j["child"]] = (px - cb * j["ct"][0] + sb * j["ct"][1], py - sb * j["ct"][0] - cb * j["ct"][1])
            jpt[j["child"]] = (px, py)
        return ang, org, jpt

    def world(self, ang, org, body, local):
        c, s = math.cos(ang[body]), math.sin(ang[body])
        return (org[body][0] + c * local[0] - s * local[1], org[body][1] + s * local[0] + c * local[1])


# ---------------------------------------------------- inverse dynamics

def cross(r, f):
    return r[0] * f[1] - r[1] * f[0]


def inverse_dynamics(model, frames, ext, h):
    """Planar Newton-Euler. frames: per sample, the coordinate dict; ext: per
    sample, {body: [(force, point, torque_z)]}; h: the sample step (s).
    Returns per interior sample k (1..n-2) the generalized force of every
    coordinate (N m for rotations, N for translations)."""
    g = model.gravity
    names = list(model.bodies)
    P = [model.poses(q) for q in frames]
    com = [{b: model.world(p[0], p[1], b, model.bodies[b]["com"]) for b in names} for p in P]
    out = []
    children = {b: [j for j in model.joints if j["parent"] == b] for b in names}
    for k in range(1, len(frames) - 1):
        acc, alpha = {}, {}
        for b in names:
            acc[b] = [(com[k + 1][b][i] - 2 * com[k][b][i] + com[k - 1][b][i]) / (h * h) for i in (0, 1)]
            alpha[b] = (P[k + 1][0][b] - 2 * P[k][0][b] + P[k - 1][0][b]) / (h * h)
        F, M, Q = {}, {}, {}
        for j in reversed(model.joints):
            b = j["child"]
            m, I = model.bodies[b]["mass"], model.bodies[b]["inertia"][2]
            c = com[k][b]
            jp = P[k][2][b]
            f = [m * acc[b][i] - m * g[i] for i in (0, 1)]
            mom = I * alpha[b]
            for (fe, pe, te) in ext[k].get(b, []):
                f = [f[0] - fe[0], f[1] - fe[1]]
                mom -= cross((pe[0] - c[0], pe[1] - c[1]), fe) + te
            for cj in children[b]:
                fc, mc, pc = F[cj["child"]], M[cj["child"]], P[k][2][cj["child"]]
                f = [f[0] + fc[0], f[1] + fc[1]]
                mom += mc + cross((pc[0] - c[0], pc[1] - c[1]), fc)
            mom -= cross((jp[0] - c[0], jp[1] - c[1]), f)
            F[b], M[b] = f, mom
            if j["type"] == "PlanarJoint":
                Q[j["coords"][0]], Q[j["coords"][1]], Q[j["coords"][2]] = mom, f[0], f[1]
            else:
                Q[j["coords"][0]] = mom
        out.append(Q)
    return out


# ------------------------------------------------------------- the run

def run(build, tmp, rate, t0, t1):
    gait = os.path.join(build, "gait")
    files = {k: os.path.join(tmp, n) for k, n in
             dict(mot="walk.mot", grf="walk_grf.mot", xml="walk_grf.xml", osim="walk.osim", csv="walk.csv").items()}
    cmd = [gait, "simulate", "--preset", "level", "--from", str(t0), "--to", str(t1), "--rate", str(rate),
           "--quiet", "--mot", files["mot"], "--grf", files["grf"], "--external-loads", files["xml"],
           "--osim", files["osim"], "--csv", files["csv"]]
    rc = subprocess.call(cmd)
    check(rc == 0, "gait simulate exit %d" % rc)
    spec = read_spec(subprocess.check_output([gait, "model", "--show", "--preset", "level"]).decode())
    return files, spec


def check_structure(files, spec, model, xmlroot):
    m = model.model
    check(m.findtext("length_units") == "meters", "length_units %r" % m.findtext("length_units"))
    check(m.findtext("force_units") == "N", "force_units %r" % m.findtext("force_units"))
    check(model.gravity == [0, -spec["gravity"], 0], "gravity %r" % model.gravity)
    ours = ["trunk", "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"]
    osim = ["pelvis", "femur_r", "tibia_r", "calcn_r", "femur_l", "tibia_l", "calcn_l"]
    check(list(model.bodies) == osim, "bodies %r" % list(model.bodies))
    total = 0.0
    for a, b in zip(ours, osim):
        B = model.bodies[b]
        total += B["mass"]
        check(B["mass"] == spec["body.%s.mass" % a], "%s mass %g" % (b, B["mass"]))
        check(B["com"][:2] == [spec["body.%s.com_x" % a], spec["body.%s.com_y" % a]], "%s COM %r" % (b, B["com"]))
        check(B["inertia"][2] == spec["body.%s.inertia" % a], "%s Izz %g" % (b, B["inertia"][2]))
        I = B["inertia"]
        check(I[0] + I[1] >= I[2] and I[1] + I[2] >= I[0] and I[0] + I[2] >= I[1], "%s inertia not physical" % b)
    check(abs(total - 80.0) < 1e-12, "total mass %g, not 80 kg" % total)
    for j, a in zip(model.joints[1:], ours[1:]):
        check(j["pt"][:2] == [spec["body.%s.joint_x" % a], spec["body.%s.joint_y" % a]],
              "joint %s offset %r" % (j["name"], j["pt"]))
        check(j["ct"] == [0, 0, 0], "joint %s child offset %r" % (j["name"], j["ct"]))
    coords = [c for j in model.joints for c in j["coords"]]
    name, head, labels, _ = read_storage(files["mot"])
    check(sorted(labels[1:]) == sorted(coords), ".mot columns %r are not the .osim's coordinates %r" % (labels, coords))
    check(head.get("inDegrees") == "yes", ".mot inDegrees=%s" % head.get("inDegrees"))
    # ranges in radians, from the range stops of model.md sec. 4
    rng = {c: r for j in model.joints for c, r in j["ranges"].items()}
    d = math.pi / 180
    for S in "rl":
        check(abs(rng["hip_flexion_" + S][0] - (180 - spec["range_hip_hi"]) * d) < 1e-12, "hip range")
        check(abs(rng["knee_angle_" + S][1] - (spec["range_knee_hi"] - 180) * d) < 1e-12, "knee range")
        check(abs(rng["ankle_angle_" + S][0] - (90 - spec["range_ankle_hi"]) * d) < 1e-12 and
              abs(rng["ankle_angle_" + S][1] - (90 - spec["range_ankle_lo"]) * d) < 1e-12, "ankle range")
    # the muscles
    mus = {"ILPSO": "iliopsoas", "GMAX": "glut_max", "HAMS": "hamstrings", "RF": "rect_fem", "VAS": "vasti",
           "GAS": "gastroc", "SOL": "soleus", "TA": "tib_ant"}
    found = {e.get("name"): e for e in m.find("ForceSet/objects") if e.tag == "Millard2012EquilibriumMuscle"}
    check(len(found) == 16, "%d muscles, not 16" % len(found))
    for S in "rl":
        for M, o in mus.items():
            e = found.get("%s_%s" % (o, S))
            if not check(e is not None, "muscle %s_%s missing" % (o, S)):
                continue
            check(float(e.findtext("max_isometric_force")) == spec["mtu.%s.fmax" % M], "%s F_max" % o)
            check(float(e.findtext("optimal_fiber_length")) == spec["mtu.%s.lopt" % M], "%s l_opt" % o)
            check(float(e.findtext("max_contraction_velocity")) == spec["mtu.%s.vmax" % M], "%s v_max" % o)
            check(float(e.findtext("pennation_angle_at_optimal")) == 0.0, "%s pennation" % o)
            for pp in e.find("GeometryPath/PathPointSet/objects"):
                body = pp.findtext("socket_parent_frame").replace("/bodyset/", "")
                check(body in model.bodies, "%s path point on %s" % (o, body))
    geoms = {e.get("name") for e in m.find("ContactGeometrySet/objects")}
    for e in m.find("ContactGeometrySet/objects"):
        if e.tag == "ContactSphere":
            check(float(e.findtext("radius")) == spec["sphere_radius"], "sphere radius")
            check(e.findtext("socket_frame").replace("/bodyset/", "") in model.bodies, "sphere frame")
    for e in m.find("ForceSet/objects"):
        if e.tag == "HuntCrossleyForce":
            for g in e.findtext("HuntCrossleyForce__ContactParametersSet/objects/"
                                "HuntCrossleyForce__ContactParameters/geometry").split():
                check(g in geoms, "contact geometry %s unknown" % g)
        if e.tag == "CoordinateLimitForce":
            check(e.findtext("coordinate") in coords, "limit force on %s" % e.findtext("coordinate"))
    # the external loads: bodies, frames, columns, the data file
    el = xmlroot.find("ExternalLoads")
    _, _, glabels, _ = read_storage(files["grf"])
    check(el.findtext("datafile") == os.path.basename(files["grf"]), "datafile %r" % el.findtext("datafile"))
    bodies = []
    for ef in el.find("objects"):
        bodies.append(ef.findtext("applied_to_body"))
        check(ef.findtext("applied_to_body") in model.bodies, "external force on %s" % ef.findtext("applied_to_body"))
        check(ef.findtext("force_expressed_in_body") == "ground" and ef.findtext("point_expressed_in_body") == "ground",
              "external force not expressed in ground")
        for key in ("force_identifier", "point_identifier", "torque_identifier"):
            for a in "xyz":
                col = ef.findtext(key) + a
                check(col in glabels, "column %s (%s) not in the GRF file" % (col, key))
    check(sorted(bodies) == ["calcn_l", "calcn_r"], "external forces on %r" % bodies)


def external_loads(xmlroot, grf, k):
    """{body: [(force, point, torque_z)]} of sample k."""
    out = {}
    for ef in xmlroot.find("ExternalLoads/objects"):
        fi, pi, ti = (ef.findtext(x) for x in ("force_identifier", "point_identifier", "torque_identifier"))
        out.setdefault(ef.findtext("applied_to_body"), []).append(
            ((grf[fi + "x"][k], grf[fi + "y"][k]), (grf[pi + "x"][k], grf[pi + "y"][k]), grf[ti + "z"][k]))
    return out


JOINTS = [("hip_flexion_r", "moment_hip_r", -1), ("knee_angle_r", "moment_knee_r", 1),
          ("ankle_angle_r", "moment_ankle_r", -1), ("hip_flexion_l", "moment_hip_l", -1),
          ("knee_angle_l", "moment_knee_l", 1), ("ankle_angle_l", "moment_ankle_l", -1)]
# the library's moments are hip extensor +, knee extensor +, ankle
# plantarflexor + (model.md sec. 12); OpenSim's generalized forces act along
# hip flexion, knee extension (knee_angle) and ankle dorsiflexion


def compare(model, xmlroot, mot, grf, csv, stride, step, mutate=None):
    """Inverse dynamics every `step`-th sample over the stride [k0, k1]:
    per coordinate the error against the library's moment at each sample."""
    k0, k1 = stride
    ks = list(range(k0 - step, k1 + step + 1, step))
    h = (mot["time"][ks[1]] - mot["time"][ks[0]])
    d = math.pi / 180
    frames, ext = [], []
    for k in ks:
        q = {c: mot[c][k] * (d if model.coord_kind[c] == "rot" else 1.0) for c in model.coord_kind}
        e = external_loads(xmlroot, grf, k)
        if mutate:
            q, e = mutate(q, e)
        frames.append(q)
        ext.append(e)
    Q = inverse_dynamics(model, frames, ext, h)
    err, ref = {}, {}
    for c, col, sgn in JOINTS:
        ref[c] = [sgn * csv[col][k] for k in ks[1:-1]]
        err[c] = [Q[i][c] - ref[c][i] for i in range(len(Q))]
    res = {c: [Q[i][c] for i in range(len(Q))] for c in ("pelvis_tx", "pelvis_ty", "pelvis_tilt")}
    return err, ref, res, ks[1:-1]


class LCG:
    """A reproducible uniform [0, 1) sequence (no dependence on random's)."""

    def __init__(self, seed):
        self.x = seed

    def next(self):
        self.x = (6364136223846793005 * self.x + 1442695040888963407) % 2 ** 64
        return (self.x >> 11) / float(2 ** 53)


def rms(x):
    return math.sqrt(sum(v * v for v in x) / len(x))


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    rate = int(os.environ.get("TEST_OPENSIM_RATE", "1000"))
    with tempfile.TemporaryDirectory() as tmp:
        files, spec = run(build, tmp, rate, 3.0, 5.5)
        model = Model(parse_xml(files["osim"]))
        xmlroot = parse_xml(files["xml"])
        check_structure(files, spec, model, xmlroot)
        _, _, _, mot = read_storage(files["mot"])
        _, _, _, grf = read_storage(files["grf"])
        csv, units = read_csv(files["csv"])
        check(units["moment_hip_r"] == "N m", "CSV moment unit %r" % units["moment_hip_r"])
    check(mot["time"] == grf["time"] == csv["time"], "the three files' times differ")
    # one stride: right heel strike (mode_r turns 0, stance) to the next
    hs = [k for k in range(1, len(csv["time"])) if csv["mode_r"][k] == 0 and csv["mode_r"][k - 1] != 0]
    if not check(len(hs) >= 2, "fewer than two right heel strikes in the window"):
        return 1
    stride = (hs[0], hs[1])
    print("test_opensim: stride %.3f-%.3f s, %d samples at %d Hz" % (csv["time"][hs[0]], csv["time"][hs[1]],
                                                                    hs[1] - hs[0] + 1, rate))
    e1, ref, res, ks = compare(model, xmlroot, mot, grf, csv, stride, 1)
    e2, _, _, ks2 = compare(model, xmlroot, mot, grf, csv, stride, 2)
    # The tolerance, from the differentiation error. The central second
    # difference errs by O(h^p): p = 2 where the motion is smooth, p = 1 at
    # the samples next to a contact sphere's touch-down or a gait mode
    # switch (the jerk jumps there). For any p >= 1 the step-h error is at
    # most the change from step 2h to step h, |M_2h - M_h| / (2^p - 1) <=
    # |M_2h - M_h|; twice that, in RMS over the stride, also covers the
    # samples of the few-ms contact transients that are not yet in the
    # asymptotic regime at h = 1 ms and the integrator's dense-output error
    # (which does not shrink with h). Plus the files' 10 significant digits:
    # the same pass with every coordinate moved by a pseudo-random half unit
    # of its last printed digit, measured.
    idx2 = {k: i for i, k in enumerate(ks2)}
    dh = {c: [e2[c][idx2[k]] - e1[c][i] for i, k in enumerate(ks) if k in idx2] for c in e1}
    rnd = LCG(2385)

    def rounding(q, e):
        out = {}
        for c, v in q.items():
            u = 10.0 ** (math.floor(math.log10(abs(v / (math.pi / 180) if model.coord_kind[c] == "rot" else v))) - 9) \
                if v != 0 else 0.0
            out[c] = v + (rnd.next() - 0.5) * u * (math.pi / 180 if model.coord_kind[c] == "rot" else 1.0)
        return out, e

    en, _, resn, _ = compare(model, xmlroot, mot, grf, csv, stride, 1, rounding)
    floor = {c: rms([en[c][i] - e1[c][i] for i in range(len(ks))]) for c in en}
    tol = {c: 2.0 * rms(dh[c]) + floor[c] for c in e1}
    print("test_opensim: | coordinate | peak moment (N m) | RMS error (N m) | max error (N m) | "
          "RMS of M_2h - M_h (N m) | rounding (N m) | tolerance on the RMS error (N m) |")
    ok = True
    for c, _, _ in JOINTS:
        peak = max(abs(v) for v in ref[c])
        print("test_opensim: | %s | %.1f | %.4f | %.2f | %.4f | %.4f | %.4f |" % (c, peak, rms(e1[c]),
              max(abs(v) for v in e1[c]), rms(dh[c]), floor[c], tol[c]))
        ok &= check(rms(e1[c]) <= tol[c], "%s: RMS error %.4f N m over the stride > tolerance %.4f" %
                    (c, rms(e1[c]), tol[c]))
    # the pelvis residuals: exactly 0 for exact accelerations (the exported
    # forces are all the external loads), so the same bound
    _, _, res2, _ = compare(model, xmlroot, mot, grf, csv, stride, 2)
    for c in res:
        d = [res2[c][idx2[k]] - res[c][i] for i, k in enumerate(ks) if k in idx2]
        fl = rms([resn[c][i] - res[c][i] for i in range(len(ks))])
        print("test_opensim: residual %s RMS %.4f %s (tolerance %.4f)" % (c, rms(res[c]),
              "N m" if c == "pelvis_tilt" else "N", 2.0 * rms(d) + fl))
        check(rms(res[c]) <= 2.0 * rms(d) + fl, "residual %s above its tolerance" % c)

    # mutations: each must fail the tolerance on some joint
    def cop_shift(q, e):
        return q, {b: [(f, (p[0] + 0.01, p[1]), t) for f, p, t in v] for b, v in e.items()}

    def fx_sign(q, e):
        return q, {b: [((-f[0], f[1]), p, t) for f, p, t in v] for b, v in e.items()}

    def pelvis_height(q, e):
        q = dict(q)
        q["pelvis_ty"] += 0.0661
        return q, e

    def no_free_moment(q, e):
        return q, {b: [(f, p, 0.0) for f, p, t in v] for b, v in e.items()}

    for name, fn in (("centre of pressure 1 cm forward", cop_shift), ("horizontal force sign", fx_sign),
                     ("pelvis height + 0.0661 m", pelvis_height)):
        em, _, _, _ = compare(model, xmlroot, mot, grf, csv, stride, 1, fn)
        worst = max(rms(em[c]) / tol[c] for c in em)
        print("test_opensim: mutation '%s': worst RMS error %.1f x the tolerance" % (name, worst))
        check(worst > 1.0, "the mutation '%s' passes the test: it cannot tell" % name)
    em, _, _, _ = compare(model, xmlroot, mot, grf, csv, stride, 1, no_free_moment)
    print("test_opensim: without the free moment: worst RMS error %.2f x the tolerance (informative)" %
          max(rms(em[c]) / tol[c] for c in em))
    for c, col, sgn in JOINTS:
        flipped = rms([e1[c][i] + 2 * ref[c][i] for i in range(len(ref[c]))])
        check(flipped > tol[c], "%s with the sign flipped passes" % c)

    # moment arms of the paths, against model.md sec. 7
    arms(model, mot, stride, spec)
    cli(build)
    if FAILS:
        print("test_opensim: %d check(s) failed" % len(FAILS))
        return 1
    print("test_opensim: OK")
    return 0


def cli(build):
    """The model in use is the one exported; the options' refusals."""
    gait = os.path.join(build, "gait")
    with tempfile.TemporaryDirectory() as tmp:
        model_file = os.path.join(tmp, "m.txt")
        with open(model_file, "w") as f:
            f.write("mtu.SOL.fmax 1234.5\nbody.shank_l.mass 3.75\nsphere_radius 0.02\n")
        osim = os.path.join(tmp, "w.osim")
        rc = subprocess.call([gait, "simulate", "--duration", "0.2", "--model", model_file, "--load", "8",
                              "--osim", osim, "--quiet"])
        check(rc in (0, 1), "simulate --model --osim exit %d" % rc)
        m = Model(parse_xml(osim))
        mus = {e.get("name"): e for e in m.model.find("ForceSet/objects")}
        check(float(mus["soleus_r"].findtext("max_isometric_force")) == 1234.5 and
              float(mus["soleus_l"].findtext("max_isometric_force")) == 1234.5, "--model's SOL F_max not exported")
        check(m.bodies["tibia_l"]["mass"] == 3.75 and m.bodies["tibia_r"]["mass"] == 3.5, "--model's shank mass")
        # --load 8 kg: merged into the trunk at (-0.10, 0.35) (model.md sec. 3)
        P = m.bodies["pelvis"]
        check(abs(P["mass"] - 61.5) < 1e-12, "pelvis mass %g with an 8 kg load" % P["mass"])
        check(abs(P["com"][0] - 8 * -0.10 / 61.5) < 1e-12, "pelvis COM with the load")
        radii = {float(e.findtext("radius")) for e in m.model.find("ContactGeometrySet/objects")
                 if e.tag == "ContactSphere"}
        check(radii == {0.02}, "--model's sphere radius not exported: %r" % radii)
        rc = subprocess.call([gait, "simulate", "--external-loads", os.path.join(tmp, "x.xml")],
                             stderr=subprocess.DEVNULL)
        check(rc == 2, "--external-loads without --grf: exit %d, not 2" % rc)
        check(not os.path.exists(os.path.join(tmp, "x.xml")), "--external-loads without --grf wrote a file")


def arms(model, mot, stride, spec):
    m = model.model
    mus = {"ILPSO": "iliopsoas", "GMAX": "glut_max", "HAMS": "hamstrings", "RF": "rect_fem", "VAS": "vasti",
           "GAS": "gastroc", "SOL": "soleus", "TA": "tib_ant"}
    paths = {}
    for e in m.find("ForceSet/objects"):
        if e.tag == "Millard2012EquilibriumMuscle":
            paths[e.get("name")] = [(pp.findtext("socket_parent_frame").replace("/bodyset/", ""),
                                     vec(pp.findtext("location"))) for pp in e.find("GeometryPath/PathPointSet/objects")]

    def length(q, pts):
        ang, org, _ = model.poses(q)
        w = [model.world(ang, org, b, loc) for b, loc in pts]
        return sum(math.hypot(w[i + 1][0] - w[i][0], w[i + 1][1] - w[i][1]) for i in range(len(w) - 1))

    d = math.pi / 180
    jc = {0: "hip_flexion_", 1: "knee_angle_", 2: "ankle_angle_"}
    worst = {}
    for k in range(stride[0], stride[1] + 1, 10):
        q = {c: mot[c][k] * (d if model.coord_kind[c] == "rot" else 1.0) for c in model.coord_kind}
        for S in "rl":
            for M, o in mus.items():
                pts = paths["%s_%s" % (o, S)]
                for li in range(2):
                    key = "mtu.%s.lever%d." % (M, li)
                    j = int(spec[key + "joint"])
                    if j < 0:
                        continue
                    c = jc[j] + S
                    qp, qm = dict(q), dict(q)
                    qp[c] += 1e-6
                    qm[c] -= 1e-6
                    arm = -(length(qp, pts) - length(qm, pts)) / 2e-6
                    # model.md: the torque increasing phi is sign r(phi) F;
                    # phi = 180 - hip, 180 + knee_angle, 90 - ankle (deg)
                    x = q[c] / d
                    phi = 180 - x if j == 0 else 180 + x if j == 1 else 90 - x
                    r = spec[key + "r0"]
                    if spec[key + "variable"]:
                        r *= math.cos((phi - spec[key + "phi_max"]) * d)
                    want = spec[key + "sign"] * r * (1 if j == 1 else -1)
                    check(arm * want > 0, "%s_%s at %s: path moment arm %.4f m, model %.4f m: opposite signs" %
                          (o, S, c, arm, want))
                    rel = abs(arm - want) / abs(want)
                    w = worst.setdefault("%s %s" % (o, jc[j][:-1]), [0.0, 0.0])
                    w[0] = max(w[0], rel)
                    w[1] = max(w[1], abs(arm - want))
    print("test_opensim: moment arms of the .osim paths against model.md sec. 7 over the stride "
          "(largest difference, both legs):")
    for name, (rel, ab) in sorted(worst.items()):
        print("test_opensim:   %-22s %5.1f %%  (%.1f mm)" % (name, 100 * rel, 1000 * ab))


if __name__ == "__main__":
    sys.exit(main())
