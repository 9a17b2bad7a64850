"""The report page of `vkmorph render --report DIR`, opened in headless Chromium.

Checks: the folder holds index.html, morph.webp, sheet.png and job.json, and job.json is the job --print-job prints;
every src and href of the page is a relative path to a file inside the folder (a static check of the HTML), and the
page has no script and its style loads nothing. Chromium opens it from a local HTTP server that records every
request: no console message (Chromium logs them to stderr with --enable-logging=stderr), no request that fails or
leaves the folder, exactly the page, the animation and the sheet asked for (a control page with a missing image and
a console.error shows that both are caught; every host name resolves to nothing, so the network is out of reach).
In Chromium's screenshot the contact sheet appears pixel for pixel, and so does a frame of the animation.

    check_report.py VKMORPH WORKDIR
"""
import http.server
import json
import os
import subprocess
import sys
import threading
from html.parser import HTMLParser

from PIL import Image

from anim_common import decoded_frames, fail, fresh, run

cli, work = sys.argv[1], fresh(sys.argv[2])
report = os.path.join(work, "report")
job = ["render", "-s", "96x64", "-n", "6", "--fps", "10", "--loop", "-q", "-o", os.path.join(work, "loop.gif"),
       "--report", report]
run(cli, job)
for name in ("index.html", "morph.webp", "sheet.png", "job.json"):
    if not os.path.isfile(os.path.join(report, name)):
        fail("the report has no %s" % name)
printed, _ = run(cli, job + ["--print-job"])
with open(os.path.join(report, "job.json")) as f:
    if json.load(f) != json.loads(printed):
        fail("job.json is not the job --print-job prints")
frames, info = decoded_frames(os.path.join(report, "morph.webp"))
if len(frames) != 6 or info.get("loop") != 0:
    fail("morph.webp: %d frames, loop %s (expected 6, for ever: the job loops)" % (len(frames), info.get("loop")))


class Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.scripts, self.images = [], 0, 0

    def handle_starttag(self, tag, attrs):
        self.scripts += tag == "script"
        self.images += tag == "img"
        for key, value in attrs:
            if key in ("src", "href"):
                self.links.append(value)


parser = Links()
with open(os.path.join(report, "index.html")) as f:
    page = f.read()
parser.feed(page)
if parser.scripts:
    fail("the page has a script")
if parser.images < 2:
    fail("the page shows %d images, not the animation and the sheet" % parser.images)
for link in parser.links:
    if link == "data:,":  # the empty icon, so that no favicon is asked for
        continue
    if ":" in link or link.startswith("/") or ".." in link.split("/"):
        fail("link %r is not a relative path inside the folder" % link)
    if not os.path.isfile(os.path.join(report, link)):
        fail("link %r does not resolve inside the folder" % link)
if "url(" in page or "@import" in page:
    fail("the page's style loads something")
for needle in ("correspondence", "fidelity", "Timings", "vertices", "&quot;frames&quot;: 6"):
    if needle not in page:
        fail("the page does not show %r" % needle)


class Server:
    """The work folder over HTTP on 127.0.0.1, recording every request and its status: a request the page makes
    that fails, or that reaches outside the report folder, shows here."""

    def __init__(self, root):
        requests = self.requests = []

        class Handler(http.server.SimpleHTTPRequestHandler):
            def __init__(self, *args, **kwargs):
                super().__init__(*args, directory=root, **kwargs)

            def log_request(self, code="-", size="-"):
                requests.append((self.path, int(code)))

            def log_message(self, *args):
                pass

        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()
        self.url = "http://127.0.0.1:%d/" % self.httpd.server_address[1]


def chromium(url, screenshot):
    """Opens `url` in headless Chromium (every host name resolves to nothing, so nothing from the network loads);
    returns its log lines that report console messages or failed loads."""
    command = ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--disable-extensions", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1", "--enable-logging=stderr", "--v=0",
               "--hide-scrollbars", "--window-size=1200,1400", "--force-device-scale-factor=1",
               "--user-data-dir=" + os.path.join(work, "chromium-profile"), "--screenshot=" + screenshot, url]
    result = subprocess.run(command, capture_output=True, text=True, timeout=120)
    if result.returncode != 0 or not os.path.isfile(screenshot):
        fail("chromium failed (%d):\n%s" % (result.returncode, result.stderr[-3000:]))
    return [line for line in result.stderr.splitlines()
            if "CONSOLE" in line or "Failed to load resource" in line or "net::ERR_" in line]


server = Server(work)

# The control: a page with a missing image and a console error must be caught, or the check below proves nothing.
control = os.path.join(work, "control")
os.makedirs(control)
with open(os.path.join(control, "index.html"), "w") as f:
    f.write('<!doctype html><html><head><link rel="icon" href="data:,"></head><body><img src="missing.png">'
            '<script>console.error("control")</script></body></html>')
caught = chromium(server.url + "control/index.html", os.path.join(work, "control.png"))
if not any("control" in line for line in caught):
    fail("chromium's log did not show the control page's console error:\n%s" % "\n".join(caught))
if ("/control/missing.png", 404) not in server.requests:
    fail("the control page's missing image was not seen failing: %s" % server.requests)

del server.requests[:]
shot = os.path.join(work, "report.png")
problems = chromium(server.url + "report/index.html", shot)
if problems:
    fail("the report page logged:\n%s" % "\n".join(problems))
failed = [(path, code) for path, code in server.requests if code != 200 or not path.startswith("/report/")]
if failed:
    fail("the report page's requests failed or left its folder: %s" % failed)
asked = sorted(path for path, _ in server.requests)
if asked != ["/report/index.html", "/report/morph.webp", "/report/sheet.png"]:
    fail("the report page asked for %s" % asked)
print("chromium: no console message; requests %s, all 200" % asked)


def find(screen, image, outside=None):
    """Where `image` (RGB) appears pixel for pixel in `screen` (RGB) with its corner outside the box `outside`
    (x0, y0, x1, y1), or None."""
    sw, sh = screen.size
    w, h = image.size
    screen_rows = [screen.crop((0, y, sw, y + 1)).tobytes() for y in range(sh)]
    first = image.crop((0, 0, w, 1)).tobytes()
    rows = [image.crop((0, y, w, y + 1)).tobytes() for y in range(h)]
    for y in range(sh - h + 1):
        start = screen_rows[y].find(first)
        while start >= 0:
            x = start // 3
            inside = outside and outside[0] <= x < outside[2] and outside[1] <= y < outside[3]
            if start % 3 == 0 and not inside and all(screen_rows[y + k][start:start + 3 * w] == rows[k]
                                                     for k in range(h)):
                return (x, y)
            start = screen_rows[y].find(first, start + 1)
    return None


screen = Image.open(shot).convert("RGB")
sheet = Image.open(os.path.join(report, "sheet.png")).convert("RGB")
where = find(screen, sheet)
if where is None:
    fail("the contact sheet does not appear in the screenshot %s" % shot)
print("sheet at %s in the screenshot" % (where,))
shown = None
for i, (pixels, size, _) in enumerate(frames):
    # Not one of the sheet's tiles, which are the frames themselves at this size.
    shown = find(screen, Image.frombytes("RGB", size, pixels),
                 outside=(where[0], where[1], where[0] + sheet.size[0], where[1] + sheet.size[1]))
    if shown is not None:
        print("animation frame %d at %s in the screenshot" % (i, shown))
        break
if shown is None:
    fail("no frame of the animation appears in the screenshot %s" % shot)
print("ok: the report page loads cleanly and shows the animation and the sheet")
