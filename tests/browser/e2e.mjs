// End-to-end test of the browser build in Debian's headless Chromium, driven
// by playwright-core: dist/ (from `trunk build --release`) is served on
// 127.0.0.1 and the page is checked as a user meets it.
//
//   node tests/browser/e2e.mjs DIST NATIVE_RINGWING SHOT_DIR
//
// NATIVE_RINGWING is the native command line, whose `modal` the page must
// agree with; SHOT_DIR receives the screenshots (web.png, web-tablet.png,
// web-fe.png): the test command gives it a temporary folder, and only
// scripts/web-screenshots.sh gives it docs/. Exits non-zero on the first
// failed check; prints the .wasm size and the time to first frame.
import { chromium } from "playwright-core";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";

const [dist, native, shots] = process.argv.slice(2);
if (!dist || !native || !shots) {
  console.error("usage: node tests/browser/e2e.mjs DIST NATIVE_RINGWING SHOT_DIR");
  process.exit(2);
}

const MAX_WASM_BYTES = 6 * 1024 * 1024;
const FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
  "--remote-debugging-pipe",
  "--no-startup-window",
  // Several pages animate at once: none may be throttled as a background tab.
  "--disable-background-timer-throttling",
  "--disable-backgrounding-occluded-windows",
  "--disable-renderer-backgrounding",
];
const WEBGPU_FLAGS = ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader"];

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures += 1;
}

/// The flapping frequency the command line's `modal` reports for `model`
/// (prb or fe), Hz.
function cliFlapping(design, sets = [], model = "prb") {
  const args = ["modal", design, "--json", "--model", model, ...sets.flatMap((s) => ["--set", s])];
  return JSON.parse(execFileSync(native, args, { encoding: "utf8" })).flapping_frequency_hz;
}

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".wasm": "application/wasm",
  ".css": "text/css",
  ".svg": "image/svg+xml",
  ".json": "application/json",
};

function serve(dir) {
  const root = path.resolve(dir);
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, "http://127.0.0.1");
    const rel = url.pathname === "/" ? "index.html" : decodeURIComponent(url.pathname.slice(1));
    const file = path.join(root, rel);
    if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { "content-type": TYPES[path.extname(file)] ?? "application/octet-stream" });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}

async function launch(extra) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "ringwing-chromium-"));
  return chromium.launch({
    executablePath: "/usr/bin/chromium",
    ignoreDefaultArgs: true,
    args: [...FLAGS, ...extra, `--user-data-dir=${profile}`],
  });
}

/// A page that records console errors and uncaught exceptions.
async function open(context, url, errors) {
  const page = await context.newPage();
  const log = [];
  page.on("console", (m) => {
    log.push(`${m.type()}: ${m.text()}`);
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  try {
    await page.waitForFunction(
      () => window.wasmBindings && JSON.parse(window.wasmBindings.ringwing_state()).frames >= 2,
      null,
      { timeout: 60000 },
    );
  } catch (e) {
    throw new Error(`${url} did not start: ${e}\nconsole:\n${log.join("\n")}\nerrors: ${errors.join(" | ")}`);
  }
  return page;
}

async function state(page) {
  return JSON.parse(await page.evaluate(() => window.wasmBindings.ringwing_state()));
}

/// Whether the page's frequency `page` (Hz) is the native command line's
/// `native` for the same design file, to 10⁻⁴: the browser's maths library
/// may differ from the native one in the last bit of sin and cos (they now
/// agree to every printed digit; 6 to 9·10⁻⁶ apart before the modal
/// analysis's elastic basis came from a Householder QR).
function nativeAgrees(page, native) {
  return Math.abs(page - native) <= 1e-4 * Math.abs(native);
}

/// Waits until the app has drawn `n` more frames.
async function frames(page, n = 4) {
  const start = (await state(page)).frames;
  await page.waitForFunction(
    (s) => JSON.parse(window.wasmBindings.ringwing_state()).frames >= s,
    start + n,
    { timeout: 30000 },
  );
  return state(page);
}

/// The fraction of pixels in `box` (CSS px) that differ clearly from the
/// region's most common colour, read from a screenshot.
async function ink(page, png, box) {
  return page.evaluate(
    async ({ b64, box }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement("canvas");
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext("2d");
      g.drawImage(img, 0, 0);
      const d = g.getImageData(box.x, box.y, box.w, box.h).data;
      const counts = new Map();
      for (let i = 0; i < d.length; i += 4) {
        const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
        counts.set(k, (counts.get(k) ?? 0) + 1);
      }
      const bg = [...counts.entries()].sort((a, b) => b[1] - a[1])[0][0];
      const [r, gg, b] = [bg >> 16, (bg >> 8) & 255, bg & 255];
      let far = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - r) + Math.abs(d[i + 1] - gg) + Math.abs(d[i + 2] - b) > 60) far += 1;
      }
      return far / (d.length / 4);
    },
    { b64: png.toString("base64"), box },
  );
}

/// The box around the handles (they sit on the structure), CSS px.
function structureBox(s, margin = 30) {
  const xs = s.handles.map((h) => h.x);
  const ys = s.handles.map((h) => h.y);
  const x = Math.max(0, Math.floor(Math.min(...xs) - margin));
  const y = Math.max(0, Math.floor(Math.min(...ys) - margin));
  return { x, y, w: Math.ceil(Math.max(...xs) + margin) - x, h: Math.ceil(Math.max(...ys) + margin) - y };
}

const wasm = fs.readdirSync(dist).filter((f) => f.endsWith(".wasm"));
const wasmBytes = wasm.length === 1 ? fs.statSync(path.join(dist, wasm[0])).size : NaN;
const gzipBytes = wasm.length === 1 ? zlib.gzipSync(fs.readFileSync(path.join(dist, wasm[0])), { level: 9 }).length : NaN;
check(wasmBytes < MAX_WASM_BYTES, `release .wasm ${(wasmBytes / 2 ** 20).toFixed(2)} MiB (gzip -9: ${(gzipBytes / 2 ** 20).toFixed(2)} MiB) is under 6 MiB`);

const scratch = fs.mkdtempSync(path.join(os.tmpdir(), "ringwing-e2e-"));
const server = await serve(dist);
const base = `http://127.0.0.1:${server.address().port}/`;
const f3 = cliFlapping("design3");

// WebGL2 (SwiftShader): the default path of this Chromium.
{
  const browser = await launch([]);
  const errors = [];
  const laptop = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await open(laptop, base, errors);
  const firstFrameMs = await page.evaluate(() => performance.now());
  let s = await frames(page, 10);
  check(s.backend === "Gl", `renders through WebGL2 (backend ${s.backend})`);
  const shot = await page.screenshot({ path: path.join(shots, "web.png") });
  const covered = await ink(page, shot, structureBox(s));
  check(covered > 0.02, `the canvas shows the structure (${(100 * covered).toFixed(1)} % of its box drawn)`);
  check(
    Math.abs(s.flapping_frequency_hz - f3) < 0.01,
    `shown flapping frequency ${s.flapping_frequency_hz.toFixed(4)} Hz equals the command line's ${f3.toFixed(4)} Hz`,
  );

  // The FE switch solves the beam model in the browser, stage by stage.
  // Its 0.5 s start-up took 15 to 44 s in this VM's runs on one day and
  // over 60 s in another (its speed varies by up to 2x): four minutes
  // leave room without hiding a hang.
  const f3fe = cliFlapping("design3", [], "fe");
  await page.mouse.click(s.controls["model fe"].x, s.controls["model fe"].y);
  await page.waitForFunction(
    () => JSON.parse(window.wasmBindings.ringwing_state()).fe_largest_rotation_rad !== null,
    null,
    { timeout: 240000 },
  );
  s = await frames(page);
  check(
    Math.abs(s.fe_flapping_frequency_hz - f3fe) < 0.01,
    `the FE switch shows the beam model's flapping frequency ${s.fe_flapping_frequency_hz.toFixed(3)} Hz (command line --model fe: ${f3fe.toFixed(3)} Hz)`,
  );
  const fe3 = JSON.parse(
    execFileSync(native, ["transient", "design3", "--model", "fe", "--json"], { encoding: "utf8" }),
  );
  const largest = Math.max(...fe3.samples.map((x) => Math.abs(x.wing_root_rotation)));
  check(
    Math.abs(s.fe_largest_rotation_rad - largest) < 5e-3 * largest,
    `the FE start-up in the page reaches ${s.fe_largest_rotation_rad.toFixed(5)} rad (command line transient --model fe: ${largest.toFixed(5)} rad)`,
  );
  console.log(
    `FE solve in the browser: ${(1e3 * s.fe_solve_seconds).toFixed(0)} ms for the modes and the sweep, then ${(1e3 * s.fe_start_up_seconds).toFixed(0)} ms for the 0.5 s start-up`,
  );
  await page.screenshot({ path: path.join(shots, "web-fe.png") });
  await page.mouse.click(s.controls["model prb"].x, s.controls["model prb"].y);
  s = await frames(page);

  // A hinge dragged alone (symmetry off) detunes the flapping mode.
  await page.mouse.click(s.controls.symmetric.x, s.controls.symmetric.y);
  s = await frames(page);
  check(s.symmetric === false, "the symmetry checkbox unlocks mirror editing");
  const hinge = s.handles.find((h) => h.label === "wing 0 hinge handle");
  await page.mouse.move(hinge.x, hinge.y);
  await page.mouse.down();
  // The re-solve each drag frame takes in the page (a measurement for
  // README, not a check: speed is measured by the benchmarks).
  const solves = [];
  for (let k = 1; k <= 10; k++) {
    await page.mouse.move(hinge.x + 3 * k, hinge.y + 2 * k);
    solves.push((await frames(page, 1)).solve_seconds * 1e3);
  }
  await page.mouse.up();
  solves.sort((a, b) => a - b);
  console.log(
    `re-solve per drag frame in the page: median ${solves[5].toFixed(1)} ms, largest ${solves[9].toFixed(1)} ms`,
  );
  const dragged = await frames(page);
  check(
    Math.abs(dragged.flapping_frequency_hz - f3) > 0.01,
    `dragging wing 0's hinge changes the flapping frequency (${f3.toFixed(4)} -> ${dragged.flapping_frequency_hz.toFixed(4)} Hz)`,
  );
  check(
    dragged.fragment.includes("wings.0.ring_angle=") && page.url().endsWith(`#${dragged.fragment}`),
    `the address bar holds the dragged design (#${dragged.fragment})`,
  );

  // Save downloads the design as JSON that the command line reads back.
  const [download] = await Promise.all([
    page.waitForEvent("download"),
    page.mouse.click(dragged.controls.save.x, dragged.controls.save.y),
  ]);
  const savedPath = path.join(scratch, download.suggestedFilename());
  await download.saveAs(savedPath);
  const savedHz = cliFlapping(savedPath);
  check(
    nativeAgrees(dragged.flapping_frequency_hz, savedHz),
    `Save downloads ${download.suggestedFilename()}, which the command line solves to the shown frequency (${savedHz.toFixed(6)} Hz, page ${dragged.flapping_frequency_hz.toFixed(6)} Hz)`,
  );

  // Export PNG downloads the structure to scale drawn as a PNG (its
  // signature), at four pixels to the SVG's CSS pixel (its header's width:
  // the SVG's width in mm at 96 dpi, times four).
  const [picture] = await Promise.all([
    page.waitForEvent("download"),
    page.mouse.click(dragged.controls["export png"].x, dragged.controls["export png"].y),
  ]);
  const picturePath = path.join(scratch, picture.suggestedFilename());
  await picture.saveAs(picturePath);
  const png = fs.readFileSync(picturePath);
  const pngWidth = png.length > 24 ? png.readUInt32BE(16) : 0;
  const pngHeight = png.length > 24 ? png.readUInt32BE(20) : 0;
  check(
    png.subarray(0, 8).equals(Buffer.from([137, 80, 78, 71, 13, 10, 26, 10])) &&
      pngWidth > 4 * 96 * (50 / 25.4) &&
      pngHeight > 4 * 96 * (50 / 25.4),
    `Export PNG downloads ${picture.suggestedFilename()}, a ${pngWidth} x ${pngHeight} PNG of the structure (over 50 mm each way at 384 dpi)`,
  );

  // Load opens a design from the file picker; a malformed file is refused.
  const edited = JSON.parse(fs.readFileSync(savedPath, "utf8"));
  edited.ring.thickness = 0.00017;
  const editedPath = path.join(scratch, "edited.json");
  fs.writeFileSync(editedPath, JSON.stringify(edited));
  // One handler answers every file chooser the page opens, for as long as
  // the page lives: a chooser that comes after a try has given up is still
  // answered (with the file asked for, or with none), instead of staying
  // open in headless Chromium, where no other chooser can open after it.
  let wanted = null;
  let answered = null;
  page.on("filechooser", async (chooser) => {
    const file = wanted;
    wanted = null;
    await chooser.setFiles(file ? [file] : []);
    if (file && answered) answered();
  });
  const load = async (file) => {
    // The app opens the picker in the frame after the click; a click that
    // lands while a frame is busy is tried again. The button is found
    // afresh each time: the picker beside it names the file last opened,
    // which moves it.
    for (let attempt = 1; ; attempt += 1) {
      const at = (await frames(page, 1)).controls.load;
      const chosen = new Promise((resolve) => {
        answered = resolve;
      });
      wanted = file;
      await page.mouse.click(at.x, at.y);
      const timedOut = await Promise.race([
        chosen.then(() => false),
        new Promise((resolve) => setTimeout(() => resolve(true), 15000)),
      ]);
      if (!timedOut) {
        answered = null;
        if (attempt > 1) console.log(`Load of ${path.basename(file)} needed ${attempt} clicks`);
        return frames(page, 6);
      }
      if (attempt === 3) {
        throw new Error(`no file chooser opened for ${path.basename(file)} after 3 clicks on Load`);
      }
    }
  };
  s = await load(editedPath);
  const editedHz = cliFlapping(editedPath);
  const loadedHz = s.flapping_frequency_hz;
  check(
    nativeAgrees(loadedHz, editedHz),
    `Load opens a design from the file picker (${loadedHz.toFixed(6)} Hz, command line ${editedHz.toFixed(6)} Hz)`,
  );
  const brokenPath = path.join(scratch, "broken.json");
  fs.writeFileSync(brokenPath, '{ "ring": ');
  s = await load(brokenPath);
  check(
    typeof s.message === "string" && s.message.includes("broken.json") && s.flapping_frequency_hz === loadedHz,
    `a malformed file is refused, naming it, and the design is kept (message: ${s.message})`,
  );
  await page.keyboard.press("Control+Z");
  s = await frames(page);
  check(Math.abs(s.flapping_frequency_hz - dragged.flapping_frequency_hz) < 1e-9, "Ctrl+Z undoes the load");

  // A design file dropped onto the page opens; Ctrl+Z undoes it.
  const droppedDesign = { ...edited, ring: { ...edited.ring, thickness: 0.00015 } };
  const droppedPath = path.join(scratch, "dropped.json");
  fs.writeFileSync(droppedPath, JSON.stringify(droppedDesign));
  await page.evaluate((text) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([text], "dropped.json", { type: "application/json" }));
    const canvas = document.querySelector("canvas");
    for (const type of ["dragenter", "dragover", "drop"]) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }
  }, JSON.stringify(droppedDesign));
  s = await frames(page, 8);
  const droppedHz = cliFlapping(droppedPath);
  check(
    nativeAgrees(s.flapping_frequency_hz, droppedHz) && s.message === null,
    `a dropped design file opens (${s.flapping_frequency_hz.toFixed(6)} Hz, command line ${droppedHz.toFixed(6)} Hz; message ${s.message})`,
  );
  await page.keyboard.press("Control+Z");
  s = await frames(page);
  check(Math.abs(s.flapping_frequency_hz - dragged.flapping_frequency_hz) < 1e-9, "Ctrl+Z undoes the drop");

  // The wheel zooms about the pointer; F fits again.
  {
    const before = s.handles.find((h) => h.label === "wing 0 hinge handle");
    const box = structureBox(s);
    const centre = { x: box.x + box.w / 2, y: box.y + box.h / 2 };
    await page.mouse.move(centre.x, centre.y);
    await page.mouse.wheel(0, -300);
    s = await frames(page, 6);
    const after = s.handles.find((h) => h.label === "wing 0 hinge handle");
    const ratio = Math.hypot(after.x - centre.x, after.y - centre.y) / Math.hypot(before.x - centre.x, before.y - centre.y);
    check(ratio > 1.2, `the wheel zooms the canvas about the pointer (a handle ${ratio.toFixed(2)} times as far from it)`);
    await page.keyboard.press("f");
    s = await frames(page, 4);
    const fitted = s.handles.find((h) => h.label === "wing 0 hinge handle");
    check(Math.hypot(fitted.x - before.x, fitted.y - before.y) < 1, "F fits the structure again");
  }

  // Compare: pin the design as the reference, then clear it.
  await page.mouse.click(s.controls["pin reference"].x, s.controls["pin reference"].y);
  s = await frames(page, 4);
  check(typeof s.reference === "string", `Pin as reference pins the design (reference ${s.reference})`);
  await page.screenshot({ path: path.join(shots, "web-compare.png") });
  await page.mouse.click(s.controls["clear reference"].x, s.controls["clear reference"].y);
  s = await frames(page, 4);
  check(s.reference === null, "Clear reference ends the comparison");

  // Reopened without a fragment, local storage brings the design back (the
  // app writes it there every second).
  await page.waitForTimeout(1500);
  await page.goto(base);
  await page.waitForFunction(() => window.wasmBindings && JSON.parse(window.wasmBindings.ringwing_state()).frames >= 2);
  s = await frames(page);
  check(
    Math.abs(s.flapping_frequency_hz - dragged.flapping_frequency_hz) < 1e-9,
    `reopened, local storage restores the dragged design (${s.flapping_frequency_hz.toFixed(4)} Hz)`,
  );

  // One page at a time: headless Chromium does not animate a page behind
  // another one.
  await page.close();

  // The dragged design's link, in a fresh browser profile, reproduces it.
  const fresh = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const linked = await open(fresh, `${base}#${dragged.fragment}`, errors);
  s = await frames(linked);
  // The same design (its fragment, exactly) and its frequency to 10⁻⁷ (the
  // dragged page's last solve and a fresh one agree to about 10⁻⁹).
  check(
    s.fragment === dragged.fragment &&
      Math.abs(s.flapping_frequency_hz - dragged.flapping_frequency_hz) <= 1e-7 * dragged.flapping_frequency_hz,
    `its link reproduces it in a fresh profile (${s.flapping_frequency_hz.toFixed(9)} Hz, dragged ${dragged.flapping_frequency_hz.toFixed(9)} Hz; #${s.fragment})`,
  );

  // A design fragment opens that design; a typed-in one is followed. A
  // link without the presets' version (made before Designs 2 to 4 were
  // redesigned) opens the first version it was made for.
  const sets = ["ring.thickness=0.00026"];
  for (const [link, preset] of [
    [`v=2&preset=design2&${sets[0]}`, "design2"],
    [`preset=design2&${sets[0]}`, "design2-v1"],
  ]) {
    const f2 = cliFlapping(preset, sets);
    await linked.goto(`${base}#${link}`);
    s = await frames(linked);
    check(
      Math.abs(s.flapping_frequency_hz - f2) < 0.01,
      `#${link} opens ${preset} (${s.flapping_frequency_hz.toFixed(4)} Hz; command line ${f2.toFixed(4)} Hz)`,
    );
  }

  // The bench instead of free flight: a link to Design 3 on a test rig,
  // driven by a solenoid that pulls, under the quasi-steady drag, opens at
  // the command line's frequency (screenshot web-bench.png).
  {
    const bench = [
      "suspension.stiffness=50",
      "actuator.waveform=pulling",
      "actuator.current_bias=1",
      "aerodynamics.model=quasi_steady",
    ];
    const fBench = cliFlapping("design3", bench);
    await linked.goto(`${base}#v=2&preset=design3&${bench.join("&")}`);
    s = await frames(linked, 20);
    check(
      Math.abs(s.flapping_frequency_hz - fBench) < 0.01,
      `Design 3 on a test rig with a pulling solenoid and quasi-steady drag opens from its link (${s.flapping_frequency_hz.toFixed(4)} Hz; command line ${fBench.toFixed(4)} Hz)`,
    );
    await linked.screenshot({ path: path.join(shots, "web-bench.png") });
  }

  // The design-space map in the page: the cells it solves in 20 s and the
  // time they took over all frames (a measurement for README, not a check;
  // the 1600 cells take minutes at a frame budget of 6 ms).
  {
    await linked.goto(`${base}#v=2&preset=design3`);
    const before = await frames(linked);
    const header = before.controls["design map header"];
    await linked.mouse.click(header.x, header.y);
    await linked.waitForTimeout(20000);
    const { cells, seconds } = (await frames(linked, 1)).map_progress;
    check(cells > 0, `the design-space map solves its cells in the page (${cells} in 20 s)`);
    console.log(
      `design-space map in the page: ${cells} PRB cells in ${seconds.toFixed(2)} s of solving, ${(1e3 * seconds / cells).toFixed(2)} ms a cell (40 x 40: ${(1600 * seconds / cells).toFixed(1)} s)`,
    );
    await linked.mouse.click(header.x, header.y);
  }

  await linked.close();

  // A garbage fragment is refused with a message and Design 3 opens.
  const garbage = await open(fresh, `${base}#preset=design9&%3Cscript%3E=1&ring.radius=-1`, errors);
  s = await frames(garbage);
  check(
    typeof s.message === "string" && s.message.includes("rejected") && Math.abs(s.flapping_frequency_hz - f3) < 0.01,
    `a garbage fragment is refused and Design 3 opens (message: ${s.message})`,
  );

  await garbage.close();

  // On a tablet the structure still shows, clear of the side panels.
  const tablet = await browser.newContext({ viewport: { width: 1024, height: 768 }, hasTouch: true });
  const small = await open(tablet, base, errors);
  s = await frames(small, 10);
  const tabletShot = await small.screenshot({ path: path.join(shots, "web-tablet.png") });
  const box = structureBox(s);
  check(
    box.x > 150 && box.x + box.w < 1024 - 200 && (await ink(small, tabletShot, box)) > 0.02,
    `on a 1024 x 768 tablet the structure shows between the panels (x ${box.x} to ${box.x + box.w})`,
  );

  check(errors.length === 0, `no console errors (${errors.length ? errors.join(" | ") : "none"})`);
  console.log(`time to first frame: ${firstFrameMs.toFixed(0)} ms after navigation start (WebGL2, SwiftShader)`);
  await browser.close();
}

// WebGPU (SwiftShader's Vulkan adapter): the path of browsers that have it.
{
  const browser = await launch(WEBGPU_FLAGS);
  const errors = [];
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await open(context, base, errors);
  const s = await frames(page, 10);
  check(s.backend === "BrowserWebGpu", `with WebGPU enabled it renders through WebGPU (backend ${s.backend})`);
  const shot = await page.screenshot();
  const covered = await ink(page, shot, structureBox(s));
  check(covered > 0.02, `the WebGPU canvas shows the structure (${(100 * covered).toFixed(1)} %)`);
  check(Math.abs(s.flapping_frequency_hz - f3) < 0.01, "the WebGPU page shows the same flapping frequency");
  check(errors.length === 0, `no console errors with WebGPU (${errors.length ? errors.join(" | ") : "none"})`);
  await browser.close();
}

server.close();
if (failures > 0) {
  console.error(`${failures} browser check(s) failed`);
  process.exit(1);
}
console.log("all browser checks passed");
