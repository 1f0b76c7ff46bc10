#!/usr/bin/env python3
"""The viewer's window under a virtual display: `rcmsim view` driven by xdotool in Xvfb.

    viewer_gui_test.py RCMSIM SCENARIO_DIR WORK_DIR CASE

CASE is one of the functions named case_* below. The test is skipped (exit 77, the reason on
stdout) when rcmsim-view was not built (no libglfw3-dev) or Xvfb / xdotool are missing
(tools/install-deps.sh --tests installs them). What the window shows is read from its own
screenshots (the `s` key) and from the one line it prints per event on stdout.
"""
import ctypes
import json
import os
import queue
import re
import shutil
import subprocess
import sys
import threading
import time
import zlib

SKIP = 77
RCMSIM, SCENARIOS, WORK, CASE = [os.path.abspath(a) for a in sys.argv[1:4]] + [sys.argv[4]]
VIEWER = os.path.join(os.path.dirname(os.path.abspath(RCMSIM)), "rcmsim-view")
DEFAULT = os.path.join(SCENARIOS, "default.yaml")


def skip(why):
    print("SKIP: " + why)
    sys.exit(SKIP)


def fail(why):
    print("FAIL: " + why)
    sys.exit(1)


def check(cond, why):
    if not cond:
        fail(why)


# --- PNG (8-bit RGB or RGBA, not interlaced: what lodepng writes) ------------------------------
def read_png(path):
    data = open(path, "rb").read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", path + ": not a PNG")
    pos, idat, w, h, ctype = 8, b"", 0, 0, 2
    while pos < len(data):
        n = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            check(body[8] == 8 and body[12] == 0, path + ": only 8-bit, non-interlaced PNGs")
            ctype = body[9]
        elif kind == b"IDAT":
            idat += body
    bpp = {2: 3, 6: 4}[ctype]
    raw = zlib.decompress(idat)
    stride = w * bpp
    out = bytearray(h * stride)
    prev = bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out[y * stride:(y + 1) * stride] = line
        prev = line
    if bpp == 4:
        rgb = bytearray(w * h * 3)
        rgb[0::3], rgb[1::3], rgb[2::3] = out[0::4], out[1::4], out[2::4]
        out = rgb
    return w, h, bytes(out)


def pixel(img, x, y):
    w, _, px = img
    i = 3 * (y * w + x)
    return px[i:i + 3]


def differing(a, b, threshold, region=None):
    """Fraction of the pixels (in region x0, y0, x1, y1) whose largest channel difference is over
    threshold, and the mean absolute difference."""
    check(a[0] == b[0] and a[1] == b[1], "images of different sizes %s and %s" % (a[:2], b[:2]))
    w, h = a[0], a[1]
    x0, y0, x1, y1 = region or (0, 0, w, h)
    over, total, n = 0, 0, 0
    for y in range(y0, y1):
        i0 = 3 * (y * w + x0)
        ra, rb = a[2][i0:3 * (y * w + x1)], b[2][i0:3 * (y * w + x1)]
        for k in range(0, len(ra), 3):
            d = max(abs(ra[k] - rb[k]), abs(ra[k + 1] - rb[k + 1]), abs(ra[k + 2] - rb[k + 2]))
            total += abs(ra[k] - rb[k]) + abs(ra[k + 1] - rb[k + 1]) + abs(ra[k + 2] - rb[k + 2])
            over += d > threshold
            n += 1
    return over / n, total / (3.0 * n)


# --- the virtual display ----------------------------------------------------------------------
class Display:
    def __init__(self):
        r, w = os.pipe()
        self.proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1600x900x24",
                                      "-nolisten", "tcp"], pass_fds=(w,), stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        os.close(w)
        number = b""
        deadline = time.time() + 20
        while not number.endswith(b"\n") and time.time() < deadline:
            chunk = os.read(r, 16)
            if not chunk:
                break
            number += chunk
        os.close(r)
        check(number.strip(), "Xvfb did not start")
        self.name = ":" + number.decode().strip()

    def close(self):
        self.proc.terminate()
        self.proc.wait(10)


def send_close(display, window):
    """What a window manager's close button does: a WM_DELETE_WINDOW client message (Xlib)."""
    x = ctypes.CDLL("libX11.so.6")
    x.XOpenDisplay.restype = ctypes.c_void_p
    x.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x.XInternAtom.restype = ctypes.c_ulong
    x.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    x.XSendEvent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long, ctypes.c_void_p]
    x.XFlush.argtypes = [ctypes.c_void_p]
    x.XCloseDisplay.argtypes = [ctypes.c_void_p]

    class ClientMessage(ctypes.Structure):
        _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong), ("send_event", ctypes.c_int),
                    ("display", ctypes.c_void_p), ("window", ctypes.c_ulong),
                    ("message_type", ctypes.c_ulong), ("format", ctypes.c_int),
                    ("data", ctypes.c_long * 5)]

    class Event(ctypes.Union):
        _fields_ = [("xclient", ClientMessage), ("pad", ctypes.c_long * 24)]

    d = x.XOpenDisplay(display.encode())
    check(d, "cannot open display " + display)
    ev = Event()
    ev.xclient.type = 33  # ClientMessage
    ev.xclient.window = window
    ev.xclient.message_type = x.XInternAtom(d, b"WM_PROTOCOLS", 0)
    ev.xclient.format = 32
    ev.xclient.data[0] = x.XInternAtom(d, b"WM_DELETE_WINDOW", 0)
    x.XSendEvent(d, window, 0, 0, ctypes.byref(ev))
    x.XFlush(d)
    x.XCloseDisplay(d)


class Viewer:
    """One `rcmsim view` process on the display, its stdout read line by line."""

    def __init__(self, display, args, cwd):
        self.display = display
        self.env = dict(os.environ, DISPLAY=display.name)
        self.proc = subprocess.Popen([RCMSIM, "view"] + args, cwd=cwd, env=self.env, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)
        self.lines = queue.Queue()
        self.all = []
        threading.Thread(target=self._read, daemon=True).start()
        out = subprocess.run(["xdotool", "search", "--sync", "--name", "rcmsim view"], env=self.env,
                             capture_output=True, text=True, timeout=60)
        ids = out.stdout.split()
        check(ids, "no viewer window appeared: " + self.proc.stderr.read() if self.proc.poll() is not None else "")
        self.window = int(ids[0])
        self.wait(r"^view: (live|replay)")

    def _read(self):
        for line in self.proc.stdout:
            self.lines.put(line.rstrip("\n"))

    def wait(self, pattern, timeout=60):
        deadline = time.time() + timeout
        while time.time() < deadline:
            try:
                line = self.lines.get(timeout=max(0.01, deadline - time.time()))
            except queue.Empty:
                break
            self.all.append(line)
            m = re.search(pattern, line)
            if m:
                return m
        fail("no line matching %r within %g s; got: %s" % (pattern, timeout, self.all[-8:]))

    def xdo(self, *args):
        subprocess.run(["xdotool"] + [str(a) for a in args], env=self.env, check=True, timeout=30)

    def key(self, name):
        self.xdo("key", "--window", self.window, name)

    def screenshot(self):
        self.key("s")
        m = self.wait(r"^view: screenshot (.*\.png) \(t = ([0-9.]+) s\)")
        return read_png(m.group(1)), float(m.group(2))

    def select_at(self, x, y):
        """Double-clicks at window pixel (x, y); the selected body's name, or None."""
        self.xdo("mousemove", "--window", self.window, x, y)
        self.xdo("click", "--repeat", 2, "--delay", 60, 1)
        m = self.wait(r"^view: (selected body (\S+)|selection cleared)")
        return m.group(2)

    def close(self):
        send_close(self.display.name, self.window)
        return self.finish()

    def finish(self, timeout=120):
        try:
            self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            fail("the viewer did not exit")
        while not self.lines.empty():
            self.all.append(self.lines.get())
        err = self.proc.stderr.read()
        check(self.proc.returncode >= 0, "the viewer died of signal %d: %s" % (-self.proc.returncode, err))
        return self.proc.returncode, err


def find_arm_pixel(v, w, h):
    """A pixel where the arm is (a double-click selects one of its links) and one where nothing is."""
    arm, empty = None, None
    for fy in (0.35, 0.5, 0.2, 0.65):
        for fx in (0.38, 0.45, 0.55, 0.32, 0.62, 0.9, 0.1):
            x, y = int(fx * w), int(fy * h)
            name = v.select_at(x, y)
            if name and name.startswith("link") and arm is None:
                arm = (x, y, name)
            if name is None and empty is None:
                empty = (x, y)
            if arm and empty:
                return arm, empty
    fail("no pixel of the window selects an arm link (got %s)" % v.all[-10:])


# --- the cases --------------------------------------------------------------------------------
def case_opens_and_draws(display, work):
    v = Viewer(display, [DEFAULT, "--paused", "--size", "1280x720", "--out", work + "/o"], work)
    img, _ = v.screenshot()
    check(img[0] == 1280 and img[1] == 720, "screenshot size %s, expected 1280x720" % (img[:2],))
    (ax, ay, name), (ex, ey) = find_arm_pixel(v, 1280, 720)
    a, e = pixel(img, ax, ay), pixel(img, ex, ey)
    d = max(abs(a[i] - e[i]) for i in range(3))
    print("arm (%s) at (%d, %d): %s; nothing at (%d, %d): %s" % (name, ax, ay, tuple(a), ex, ey, tuple(e)))
    check(d > 40, "the arm's pixel %s is the background's %s" % (tuple(a), tuple(e)))
    # running a moment: the HUD's text (top left), the live figure's RCM curve (orange, top
    # right) and the reference path (green, through the translucent tissue plate) are drawn
    v.key("space")
    time.sleep(1.5)
    v.key("space")
    v.wait(r"^view: paused at t = ")
    img, t = v.screenshot()
    w, h = img[0], img[1]

    def count(pred, region):
        x0, y0, x1, y1 = region
        n = 0
        for y in range(y0, y1):
            row = img[2][3 * (y * w + x0):3 * (y * w + x1)]
            for k in range(0, len(row), 3):
                n += pred(row[k], row[k + 1], row[k + 2])
        return n
    hud = count(lambda r, g, b: r > 180 and g > 180 and b > 180, (0, 0, int(0.2 * w), int(0.42 * h)))
    figure = count(lambda r, g, b: r > 200 and 80 < g < 170 and b < 80, (int(0.6 * w), 0, w, int(0.4 * h)))
    figure_elsewhere = count(lambda r, g, b: r > 200 and 80 < g < 170 and b < 80, (0, int(0.45 * h), int(0.6 * w), h))
    path = count(lambda r, g, b: g > r + 20 and g > b + 40, (0, int(0.4 * h), w, h))
    print("at t = %g s: HUD text %d px, figure curve %d px (%d outside it), path %d px" %
          (t, hud, figure, figure_elsewhere, path))
    check(hud > 500, "no HUD text in the top left")
    check(figure > 100 and figure_elsewhere == 0, "no live figure curve in the top right")
    check(path > 20, "no reference path drawn")
    code, err = v.close()
    check(code == 3, "closing a paused run: exit %d, expected 3 (closed before its end): %s" % (code, err))


def case_pause(display, work):
    v = Viewer(display, [DEFAULT, "--size", "800x450", "--out", work + "/o"], work)
    time.sleep(1.5)
    running_a, ta = v.screenshot()
    time.sleep(0.5)
    running_b, tb = v.screenshot()
    check(tb > ta, "a running view's time did not move: %g then %g s" % (ta, tb))
    check(differing(running_a, running_b, 0)[0] > 0, "a running view's frames did not change")
    v.key("space")
    t_pause = float(v.wait(r"^view: paused at t = ([0-9.]+) s").group(1))
    a, t1 = v.screenshot()
    time.sleep(1.0)
    b, t2 = v.screenshot()
    check(t1 == t_pause and t2 == t_pause, "paused at %g s, screenshots at %g and %g s" % (t_pause, t1, t2))
    frac, mean = differing(a, b, 0)
    check(frac == 0.0, "a paused view changed: %.4f of the pixels (mean %.3f)" % (frac, mean))
    v.key("space")
    v.wait(r"^view: resumed at t = ")
    time.sleep(0.5)
    _, t3 = v.screenshot()
    check(t3 > t_pause, "resumed, the time did not move on from %g s" % t_pause)
    code, _ = v.close()
    check(code == 3, "exit %d after close, expected 3" % code)


def case_step_restart(display, work):
    v = Viewer(display, [DEFAULT, "--paused", "--size", "800x450", "--out", work + "/o"], work)
    times = []
    for _ in range(3):
        v.key("Right")
        times.append(float(v.wait(r"^view: step to t = ([0-9.]+) s").group(1)))
    period = times[1] - times[0]
    print("steps at", times)
    check(times[0] == 0.0, "the first step is at t = %g s, expected 0" % times[0])
    check(period > 0 and abs((times[2] - times[1]) - period) < 1e-9, "steps not one period apart: %s" % times)
    _, t = v.screenshot()
    check(abs(t - times[2]) < 1e-9, "the screenshot is at %g s, the last step at %g s" % (t, times[2]))
    v.key("space")
    time.sleep(1.0)
    v.key("space")
    t_run = float(v.wait(r"^view: paused at t = ([0-9.]+) s").group(1))
    check(t_run > 0.3, "resumed for 1 s, the run reached only %g s" % t_run)
    v.key("BackSpace")
    v.wait(r"^view: restarted at t = 0")
    _, t0 = v.screenshot()
    check(t0 == 0.0, "after restart the view is at %g s" % t0)
    v.key("Right")
    check(float(v.wait(r"^view: step to t = ([0-9.]+) s").group(1)) == 0.0, "the restarted run's first step is not at 0")
    code, _ = v.close()
    check(code == 3, "exit %d, expected 3" % code)
    m = json.load(open(work + "/o/metrics.json"))
    check(m["control_steps"] == 1, "the restarted run's metrics count %d steps, expected 1" % m["control_steps"])


def csv_rows(path):
    lines = open(path).read().splitlines()
    head = lines[0].split(",")
    return head, [[float(x) if x else float("nan") for x in l.split(",")] for l in lines[1:]]


def case_push(display, work):
    # into the insertion fast (the approach takes about 10 s), then a push on the arm
    out = work + "/o"
    v = Viewer(display, [DEFAULT, "--speed", "4", "--size", "1280x720", "--max-time", "17", "--out", out], work)
    v.wait(r"^view: phase insertion at t = ", 60)
    v.key("space")
    v.wait(r"^view: paused at t = ")
    (ax, ay, name), _ = find_arm_pixel(v, 1280, 720)
    check(v.select_at(ax, ay) == name, "the arm's pixel no longer selects %s" % name)
    v.key("minus")
    v.key("minus")
    v.wait(r"^view: speed 1x")
    v.key("space")
    v.wait(r"^view: resumed")
    v.xdo("mousemove", "--window", v.window, ax, ay)
    v.xdo("keydown", "ctrl")
    v.xdo("mousedown", 1)
    m0 = v.wait(r"^view: push on body (\S+) at t = ([0-9.]+) s")
    for _ in range(6):
        v.xdo("mousemove_relative", "--", 2, -1)
        time.sleep(0.05)
    time.sleep(0.6)
    v.xdo("mouseup", 1)
    v.xdo("keyup", "ctrl")
    m1 = v.wait(r"^view: push released at t = ([0-9.]+) s \(peak ([0-9.]+) N\)")
    t_on, t_off, peak = float(m0.group(2)), float(m1.group(1)), float(m1.group(2))
    print("push on %s from %.3f to %.3f s, peak %.2f N" % (m0.group(1), t_on, t_off, peak))
    check(peak > 0.5, "the push's peak force %.3f N is no push" % peak)
    check(peak <= 50.0 + 1e-9, "the push's peak force %.3f N is over the viewer's 50 N cap" % peak)
    end = v.wait(r"^view: run ended \((\S+)\)", 120)
    code, err = v.close()
    check(code in (0, 4), "exit %d: %s %s" % (code, end.group(0), err))
    m = json.load(open(out + "/metrics.json"))
    check(m["perturbation"]["count"] >= 1, "metrics.json counts %s pushes" % m["perturbation"])
    head, rows = csv_rows(out + "/timeseries.csv")
    ip, ir, it = head.index("perturbation_n"), head.index("rcm_error_m"), head.index("t_s")
    pushed = [r for r in rows if r[ip] > 0]
    check(pushed, "no row records the push")
    check(abs(pushed[0][it] - t_on) < 0.2, "the CSV's push starts at %g s, the view said %g s" % (pushed[0][it], t_on))
    # the push moved the arm: the RCM error under it rose over its level before
    before = [r[ir] for r in rows if t_on - 1.0 <= r[it] < t_on]
    during = [r[ir] for r in rows if r[ip] > 0]
    after = [r[ir] for r in rows if r[it] > pushed[-1][it] + 2.0]
    print("RCM error max before %.3g m, during %.3g m, 2 s after the push %.3g m" % (max(before), max(during), max(after)))
    check(max(during) > 3 * max(before), "the push did not move the tool at the incision")
    check(after and max(after) < 0.2 * max(during), "the controller did not recover from the push")
    check(m["completed"], "the run aborted: %s" % m["abort_reason"])


def case_replay_matches_render(display, work):
    run_dir = work + "/run"
    r = subprocess.run([RCMSIM, "run", DEFAULT, "--max-time", "12", "--no-plots", "--quiet", "--out", run_dir],
                       capture_output=True, text=True, timeout=300)
    check(r.returncode in (0, 4), "rcmsim run failed: %s" % r.stderr)
    for at in (0.5, 6.25, 11.5):
        png = "%s/render_%g.png" % (work, at)
        r = subprocess.run([RCMSIM, "render", DEFAULT, "--at", str(at), "--out", png], capture_output=True, text=True,
                           timeout=300)
        check(r.returncode == 0, "render --at %g: %s" % (at, r.stderr))
        ref = read_png(png)
        v = Viewer(display, [run_dir, "--at", str(at), "--video-frame", "--size", "%dx%d" % ref[:2]], work)
        img, t = v.screenshot()
        code, _ = v.close()
        check(code == 0, "replay exit %d" % code)
        frac, mean = differing(img, ref, 24)
        print("t = %g s: %.4f of the pixels differ by more than 24 levels, mean difference %.3f" % (t, frac, mean))
        check(abs(t - at) < 1e-9, "the replay is at %g s, asked %g" % (t, at))
        check(frac < 0.01 and mean < 1.5, "the replayed frame at %g s is not render --at's" % at)
    # and the frames differ between instants: the comparison can fail
    a, b = read_png("%s/render_0.5.png" % work), read_png("%s/render_11.5.png" % work)
    apart = differing(a, b, 24)
    print("render --at 0.5 s vs 11.5 s: %.4f of the pixels differ, mean %.3f" % apart)
    check(apart[0] > 0.02, "frames 11 s apart are the same")


def case_close_writes_outputs(display, work):
    out = work + "/o"
    v = Viewer(display, [DEFAULT, "--size", "800x450", "--out", out], work)
    time.sleep(2.0)
    code, err = v.close()
    line = v.wait(r"^view: closed at t = ([0-9.]+) s") if not any("closed at" in l for l in v.all) else None
    check(code == 3, "exit %d after closing, expected 3: %s" % (code, err))
    m = json.load(open(out + "/metrics.json"))
    check(m["completed"] is False and m["abort_reason"] == "closed",
          "metrics.json: completed %s, abort_reason %r" % (m["completed"], m["abort_reason"]))
    head, rows = csv_rows(out + "/timeseries.csv")
    check(len(rows) > 100 and abs(rows[-1][0] - m["sim_time_s"]) < 1e-9,
          "timeseries.csv has %d rows to %g s, metrics.json ends at %g s" % (len(rows), rows[-1][0], m["sim_time_s"]))
    check(os.path.exists(out + "/report.html") and os.path.exists(out + "/errors.png"), "report or figures missing")
    del line


def case_no_display(display, work):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run([RCMSIM, "view", DEFAULT, "--out", work + "/o"], env=env, capture_output=True, text=True,
                       timeout=60)
    check(r.returncode == 1, "exit %d without a display, expected 1" % r.returncode)
    check(r.stderr == "rcmsim: error: no display: set DISPLAY, or use rcmsim run --video\n", "stderr %r" % r.stderr)
    check(not os.path.exists(work + "/o"), "something was written without a display")
    r = subprocess.run([RCMSIM, "view", DEFAULT], env=dict(env, DISPLAY=":1234"), capture_output=True, text=True,
                       timeout=60)
    check(r.returncode == 1 and r.stderr.startswith("rcmsim: error: no display: set DISPLAY") and
          r.stderr.count("\n") == 1, "an X server that is not there: exit %d, %r" % (r.returncode, r.stderr))


def case_live_run_is_rcmsim_run(display, work):
    """The window steps every control step (it draws fewer frames when it must, never fewer
    steps): its outputs are `rcmsim run`'s, to the byte, at any speed."""
    args = ["--max-time", "4", "--no-plots"]
    r = subprocess.run([RCMSIM, "run", DEFAULT, "--quiet", "--out", work + "/run"] + args, capture_output=True,
                       text=True, timeout=300)
    check(r.returncode in (0, 4), "rcmsim run: %s" % r.stderr)
    for speed in ("max", "2"):
        out = work + "/view_" + speed
        v = Viewer(display, [DEFAULT, "--speed", speed, "--close-at-end", "--size", "640x360", "--out", out] + args,
                   work)
        code, err = v.finish()
        check(code == r.returncode, "view exit %d, run's %d: %s" % (code, r.returncode, err))
        check(open(out + "/timeseries.csv").read() == open(work + "/run/timeseries.csv").read(),
              "speed %s: the view's timeseries.csv is not rcmsim run's" % speed)

        def strip(path):
            m = json.load(open(path))
            for k in ("wall_time_s", "realtime_factor", "plant_wall_time_s", "controller_wall_time_s"):
                m.pop(k)
            return m
        check(strip(out + "/metrics.json") == strip(work + "/run/metrics.json"),
              "speed %s: the view's metrics.json is not rcmsim run's" % speed)
        print("speed %s: %s" % (speed, [l for l in v.all if l.startswith("view: drew")] or v.all[-1:]))


def case_bad_input(display, work):
    """Each bad input: one line naming what is wrong, the documented exit status, nothing written."""
    env = dict(os.environ, DISPLAY=display.name)

    def view(*args):
        r = subprocess.run([RCMSIM, "view"] + list(args), env=env, capture_output=True, text=True, timeout=120,
                           cwd=work)
        check(r.returncode >= 0, "view %s died of signal %d" % (args, -r.returncode))
        check(r.stderr.count("\n") == 1 and r.stderr.startswith("rcmsim: error: "),
              "view %s: not one error line: %r" % (args, r.stderr))
        return r.returncode, r.stderr
    os.makedirs(work + "/empty")
    code, err = view(work + "/empty")
    check(code == 2 and "empty: not a run folder: it has no scenario.yaml" in err, "empty folder: %d %r" % (code, err))
    os.makedirs(work + "/old")
    shutil.copy(DEFAULT, work + "/old/scenario.yaml")
    open(work + "/old/timeseries.csv", "w").write("t_s,phase,rcm_error_m\n0,0,0\n")
    code, err = view(work + "/old")
    check(code == 2 and "timeseries.csv: its columns are not those this rcmsim writes" in err, "old CSV: %d %r" % (code, err))
    code, err = view(DEFAULT, "--size", "10x10")
    check(code == 1 and "--size 10x10" in err, "--size 10x10: %d %r" % (code, err))
    code, err = view(DEFAULT, "--at", "3")
    check(code == 1 and "--at belongs to a replay" in err, "--at on a scenario: %d %r" % (code, err))
    code, err = view(DEFAULT, "--speed", "0")
    check(code == 1 and "--speed 0 must be > 0" in err, "--speed 0: %d %r" % (code, err))
    code, err = view(work + "/old", "--param", "duration=3")
    check(code == 1 and "a replay takes no --param" in err, "--param on a replay: %d %r" % (code, err))
    code, err = view(work + "/missing.yaml")
    check(code == 2 and "missing.yaml" in err, "a missing scenario: %d %r" % (code, err))
    code, err = view(DEFAULT, "--param", "control.period=-1", "--out", work + "/never")
    check(code == 2 and "control.period" in err, "a bad --param value: %d %r" % (code, err))
    check(not os.path.exists(work + "/never"), "a refused run wrote its folder")
    # a file where the output folder should be: refused before the window opens
    open(work + "/file", "w").write("mine")
    code, err = view(DEFAULT, "--out", work + "/file")
    check(code == 2 and open(work + "/file").read() == "mine", "--out onto a file: %d %r" % (code, err))


def main():
    if not os.path.exists(VIEWER):
        skip("rcmsim-view is not built (libglfw3-dev missing: tools/install-deps.sh)")
    case = globals().get("case_" + CASE)
    check(case is not None, "no case " + CASE)
    work = os.path.join(WORK, CASE)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    if CASE == "no_display":
        case(None, work)
        print("PASS")
        return
    for tool in ("Xvfb", "xdotool"):
        if shutil.which(tool) is None:
            skip("%s is not installed (tools/install-deps.sh --tests installs xvfb and xdotool)" % tool)
    display = Display()
    try:
        case(display, work)
    finally:
        display.close()
    print("PASS")


if __name__ == "__main__":
    main()
