#!/usr/bin/env python3
"""check_web.py - headless Chromium runs the browser page (make check-web).

Loads build/web/gait.html from disk (file://, no server) in headless Chromium,
driven over the DevTools protocol on a pipe (--remote-debugging-pipe; Python's
standard library only). It runs the default gait as fast as possible and checks:

  - no JavaScript exception or console error;
  - the status line says the run ended without a fall; the objective is shown;
  - the objective's bits (hex) on the page, from the chunked run and from one
    gait_eval, are equal to each other, and compared with the native build's
    (build/web/native.txt). Where the library declares platform-independent
    bits (tests/golden.h, from its own elementary functions) wasm, native and
    the golden must be equal. Without that file the older rule applies: if
    libgait.a calls the C library's exp, pow, sin, ... (nm), wasm (wasi-libc's
    libm) and native (glibc's) differ slightly, and the difference is reported
    and only bounded (relative 1e-2, and the same heel strikes, no fall);
    equality is required otherwise;
  - a screenshot at the end of the run (saved as BUILD/web_screenshot.png) is
    not blank: the walker canvas and the gait-cycle canvas each show many
    colours and drawn pixels.

Prints one line per finding and ends with "check_web: OK" or fails (exit 1).
Exit 0 with "skipped" when chromium cannot be started at all.
"""
import argparse
import base64
import json
import os
import pathlib
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--remote-debugging-pipe",
         # keep the page's renderer at normal priority and its timers unthrottled
         # (on a busy machine a backgrounded renderer is niced and starves)
         "--disable-renderer-backgrounding", "--disable-background-timer-throttling",
         "--disable-backgrounding-occluded-windows"]
VIEW_W, VIEW_H = 1000, 1500
RUN_TIMEOUT_S = 300
# Elementary functions whose results differ between C libraries; sqrt, fabs,
# floor, fmin, fmax and the like are exact everywhere and not listed.
LIBM = {"exp", "expm1", "exp2", "log", "log1p", "log2", "log10", "pow", "sin", "cos", "tan",
        "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "cbrt", "hypot", "erf", "erfc"}

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)
    return ok


class Browser:
    """Chromium with the DevTools protocol on fds 3 (commands) and 4 (replies)."""

    def __init__(self, chromium, profile):
        self.log = open(os.path.join(profile, "chromium.log"), "wb")
        cmd_r, self.cmd_w = os.pipe()
        self.rep_r, rep_w = os.pipe()

        def child_fds():
            os.dup2(cmd_r, 3)
            os.dup2(rep_w, 4)
        self.proc = subprocess.Popen(
            [chromium] + FLAGS + ["--user-data-dir=" + profile, "--window-size=%d,%d" % (VIEW_W, VIEW_H),
                                  "about:blank"],
            stdin=subprocess.DEVNULL, stdout=self.log, stderr=self.log,
            close_fds=False, preexec_fn=child_fds)
        os.close(cmd_r)
        os.close(rep_w)
        self.next_id = 0
        self.buf = b""
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self.buf:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.rep_r], [], [], left)[0]:
                raise TimeoutError("no reply from chromium")
            chunk = os.read(self.rep_r, 1 << 20)
            if not chunk:
                raise EOFError("chromium closed the pipe")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.cmd_w, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.log.close()


class Page:
    def __init__(self, browser):
        self.b = browser
        # the window's own tab (about:blank), which is in the foreground
        pages = []
        for _ in range(50):
            pages = [t for t in browser.send("Target.getTargets")["targetInfos"] if t["type"] == "page"]
            if pages:
                break
            time.sleep(0.1)
        target = pages[0]["targetId"] if pages else \
            browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.s = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for m in ("Runtime.enable", "Page.enable"):
            self.send(m)
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": VIEW_W, "height": VIEW_H, "deviceScaleFactor": 1, "mobile": False})

    def send(self, method, params=None, timeout=60):
        return self.b.send(method, params, self.s, timeout)

    def js(self, expr, timeout=60):
        r = self.send("Runtime.evaluate", {"expression": expr, "returnByValue": True}, timeout)
        if "exceptionDetails" in r:
            raise RuntimeError("evaluate %r: %s" % (expr, r["exceptionDetails"]))
        return r["result"].get("value")

    def wait(self, expr, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.js(expr):
                return True
            time.sleep(0.2)
        return False

    def errors(self):
        out = []
        for e in self.b.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append(p["exceptionDetails"].get("exception", {}).get("description")
                           or p["exceptionDetails"].get("text"))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append(" ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
        return out


def decode_png(data):
    """8-bit RGB/RGBA non-interlaced PNG -> (width, height, channels, rows)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, "unsupported PNG"
            ch = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * ch
    rows, prev = [], bytearray(stride)
    m7 = int.from_bytes(b"\x7f" * stride, "big")
    m8 = int.from_bytes(b"\x80" * stride, "big")
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for i in range(ch, stride):
                line[i] = (line[i] + line[i - ch]) & 255
        elif f == 2:
            # bytewise (line + prev) mod 256 on whole rows as integers: add the
            # low 7 bits of each byte, then put the top bits in without carry
            x, p = int.from_bytes(line, "big"), int.from_bytes(prev, "big")
            line = bytearray((((x & m7) + (p & m7)) ^ ((x ^ p) & m8)).to_bytes(stride, "big"))
        elif f == 3:
            for i in range(stride):
                left = line[i - ch] if i >= ch else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = line[i - ch] if i >= ch else 0
                b, c = prev[i], (prev[i - ch] if i >= ch else 0)
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, ch, rows


def region_stats(img, rect):
    """Distinct colours and the fraction of pixels unlike the region's commonest colour."""
    w, h, ch, rows = img
    x0, y0 = max(int(rect["x"]), 0), max(int(rect["y"]), 0)
    x1, y1 = min(int(rect["x"] + rect["w"]), w), min(int(rect["y"] + rect["h"]), h)
    counts = {}
    for y in range(y0, y1, 3):
        row = rows[y]
        for x in range(x0, x1, 3):
            px = bytes(row[x * ch:x * ch + 3])
            counts[px] = counts.get(px, 0) + 1
    total = sum(counts.values())
    if not total:
        return 0, 0.0
    return len(counts), 1.0 - max(counts.values()) / total


def undefined_libm(nm, lib):
    out = subprocess.run([nm, "-u", lib], capture_output=True, text=True, check=True).stdout
    names = {line.split()[-1] for line in out.splitlines() if line.strip() and not line.endswith(":")}
    return sorted(LIBM & names)


def run_with(page, text, load):
    """Runs the page with a parameter file and load; returns the final status line."""
    page.js("(() => { const s = (id, v) => { document.getElementById(id).value = v; };"
            " s('paramtext', %s); s('load', %s); s('scale', '0');"
            " document.getElementById('run').click(); })()" % (json.dumps(text), json.dumps(load)))
    page.wait("['ok','bad'].includes(document.getElementById('status').className)", RUN_TIMEOUT_S)
    return page.js("document.getElementById('status').textContent")


def read_golden(path):
    """GOLDEN_DEFAULT_OBJECTIVE of tests/golden.h as 16 hex digits, or None without one."""
    try:
        text = pathlib.Path(path).read_text()
    except OSError:
        return None
    for line in text.splitlines():
        f = line.split()
        if len(f) >= 3 and f[0] == "#define" and f[1] == "GOLDEN_DEFAULT_OBJECTIVE":
            return struct.pack(">d", float.fromhex(f[2])).hex()
    return None


def bits_to_double(h):
    return struct.unpack(">d", bytes.fromhex(h))[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chromium", default="chromium")
    ap.add_argument("--nm", default="nm")
    ap.add_argument("--page", required=True)
    ap.add_argument("--native", required=True)
    ap.add_argument("--lib", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--golden", default=str(pathlib.Path(__file__).resolve().parents[1] / "golden.h"),
                    help="the golden objectives (tests/golden.h); without it the libm rule applies")
    ap.add_argument("--docs", help="also copy the page and a smaller screenshot here (make web-docs)")
    a = ap.parse_args()

    chromium = shutil.which(a.chromium)
    if not chromium:
        print("check_web: %s not installed, skipped" % a.chromium)
        return 0
    native = dict(line.split(" ", 1) for line in pathlib.Path(a.native).read_text().splitlines())
    url = pathlib.Path(a.page).resolve().as_uri() + "#fast"
    profile = tempfile.mkdtemp(prefix="gait-chromium-")
    browser = None
    try:
        browser = Browser(chromium, profile)
        try:
            page = Page(browser)
        except (EOFError, TimeoutError) as e:
            log = pathlib.Path(profile, "chromium.log").read_bytes()[-2000:].decode(errors="replace")
            print("check_web: chromium did not start (%s), skipped\n%s" % (e, log))
            return 0
        t0 = time.monotonic()
        page.send("Page.navigate", {"url": url})
        check(page.wait("document.body && document.body.dataset.ready === '1'", 60), "page loaded, module instantiated")
        done = page.wait("['ok','bad'].includes(document.getElementById('status').className)", RUN_TIMEOUT_S)
        wall = time.monotonic() - t0
        dom = page.js("""(() => { const t = (id) => document.getElementById(id).textContent;
            return { status: t('status'), obj: t('o-obj'), hs: t('o-hs'), bits: t('bits-page'),
                     cmp: t('bits-cmp'), native: t('bits-native'), cycle: t('cycle-note'),
                     compute: t('o-wall'), t: t('o-t'),
                     walker: document.getElementById('walker').getBoundingClientRect().toJSON(),
                     plots: document.getElementById('cycle').getBoundingClientRect().toJSON() }; })()""")
        print("status: %s" % dom["status"])
        check(done, "the run ended within %d s (%.1f s from navigation)" % (RUN_TIMEOUT_S, wall))
        check("no fall" in dom["status"], "status line says 'no fall'")
        try:
            obj = float(dom["obj"])
        except ValueError:
            obj = float("nan")
        check(abs(obj - float(native["objective"])) < 1e-2 * abs(float(native["objective"])),
              "objective on the page %s, native %.8g" % (dom["obj"], float(native["objective"])))
        check(dom["hs"].replace(" ", "") == native["heel_strikes"].replace(" ", ","),
              "heel strikes right, left: page %s, native %s" % (dom["hs"], native["heel_strikes"]))
        check("strides" in dom["cycle"], "gait-cycle note: %s" % dom["cycle"])
        check(dom["native"].strip() == native["objective_hex"], "page carries the native bits %s" % dom["native"].strip())
        print("simulated %s s in %s s of compute in the page" % (dom["t"], dom["compute"]))

        # screenshot at the end of the run
        # (optimizeForSpeed: Chromium then filters every row with "Up", which
        # decode_png undoes quickly)
        shot = base64.b64decode(page.send("Page.captureScreenshot", {"format": "png", "optimizeForSpeed": True},
                                          timeout=120)["data"])
        shot_path = pathlib.Path(a.out) / "web_screenshot.png"
        shot_path.write_bytes(shot)
        img = decode_png(shot)
        if a.docs:
            small = page.send("Page.captureScreenshot", {"format": "png", "clip": {
                "x": 0, "y": 0, "width": VIEW_W, "height": VIEW_H, "scale": 0.7}}, timeout=120)["data"]
            pathlib.Path(a.docs, "web_screenshot.png").write_bytes(base64.b64decode(small))
            shutil.copyfile(a.page, pathlib.Path(a.docs, "gait.html"))
            print("docs: wrote %s/gait.html and %s/web_screenshot.png" % (a.docs, a.docs))
        print("screenshot: %s (%d x %d)" % (shot_path, img[0], img[1]))
        for name in ("walker", "plots"):
            r = dom[name]
            r = {"x": r["x"], "y": r["y"], "w": r["width"], "h": r["height"]}
            colours, drawn = region_stats(img, r)
            check(colours >= 20 and drawn >= 0.02,
                  "screenshot, %s canvas not blank: %d colours, %.1f %% drawn" % (name, colours, 100 * drawn))

        # bits: the chunked run, then one gait_eval (also its time)
        run_hex = dom["bits"].split()[0] if dom["bits"] else ""
        page.js("document.getElementById('bench').click()")
        check(page.wait("!!document.getElementById('bench').dataset.ms", RUN_TIMEOUT_S), "timed one evaluation")
        eval_ms = page.js("document.getElementById('bench').dataset.ms")
        eval_hex = page.js("document.getElementById('bits-page').textContent").split()[0]
        print("one evaluation of the default gait: %s ms in Chromium; native %s ms (%s ms CPU) when the page "
              "was built" % (eval_ms, native["eval_ms"], native.get("eval_cpu_ms", "?")))
        check(run_hex == eval_hex, "wasm: chunked run %s == gait_eval %s" % (run_hex, eval_hex))
        check(native["objective_hex"] == native["eval_hex"], "native: chunked run == gait_eval")
        libm = undefined_libm(a.nm, a.lib)
        nat = native["objective_hex"]
        golden = read_golden(a.golden)
        if golden is not None:
            # the library declares platform-independent bits (tests/golden.h,
            # docs/determinism.md): wasm, native and the golden must agree
            check(run_hex == nat, "objective bits: wasm %s == native %s" % (run_hex, nat))
            check(nat == golden, "objective bits: native %s == golden %s (tests/golden.h)" % (nat, golden))
            if libm:
                print("note: libgait.a still calls the C library's %s, off the default gait's path "
                      "(it gives the same bits above); runs that use them may differ across platforms"
                      % ", ".join(libm))
        elif run_hex == nat:
            check(True, "objective bits: wasm %s == native %s (the same bits)" % (run_hex, nat))
        elif libm:
            x, y = bits_to_double(run_hex), bits_to_double(nat)
            rel = abs(x - y) / abs(y)
            print("note: objective bits differ: wasm %s (%.17g), native %s (%.17g), relative %.2e;"
                  % (run_hex, x, nat, y, rel))
            print("note: the library still calls the C library's %s, which differ between wasi-libc and "
                  "glibc, so equality is not required yet" % ", ".join(libm))
            check(rel < 1e-2, "objective bits: relative difference %.2e < 1e-2 (known libm difference)" % rel)
        else:
            check(False, "objective bits: wasm %s != native %s although libgait.a calls no platform "
                  "elementary function (the same-bits build should make them equal)" % (run_hex, nat))

        # the status line for bad input and for a fall (no vasti: the knees give way)
        for text, load, expect, what in (("NOT_A_PARAM 1", "0", "line 1", "unknown parameter name"),
                                         ("", "-5", "Bad input", "negative load"),
                                         ("# vasti off\nG_VAS 0\n", "0", "Fell at", "a parameter file that falls")):
            status = run_with(page, text, load)
            check(expect in status, "%s: status '%s'" % (what, status))
        errs = page.errors()
        check(not errs, "no JavaScript errors" + (": " + "; ".join(errs) if errs else ""))
    finally:
        if browser:
            browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    if failures:
        print("check_web: %d failure(s)" % len(failures))
        return 1
    print("check_web: OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
