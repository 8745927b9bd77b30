// The browser test of APF Lab, in real Chromium (Debian's) through playwright-core.
//
// Run after `cargo xtask web` from web/tests: `npm ci && node browser.test.mjs`.
// Env: CHROMIUM (default: `command -v chromium`), APF_SCREENSHOT (where to write the README
// screenshot, e.g. ../../docs/screenshot.png; by default a temporary file, removed at the end, so
// that a run never changes a tracked file), APF_SCREENSHOT_PHONE (the same at 390×844).
import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import { execSync } from "node:child_process";
import { createServer } from "node:http";
import { mkdtempSync, readFileSync, writeFileSync, existsSync, mkdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, extname, join, normalize, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = join(root, "dist");
// The temporary folders of this run (the browser's profile, the CLI's renders, the default
// screenshots), removed at its end.
const temporary = [];
const tempDir = (prefix) => {
  const dir = mkdtempSync(join(tmpdir(), prefix));
  temporary.push(dir);
  return dir;
};
const screenshotPath = process.env.APF_SCREENSHOT
  ? resolve(process.env.APF_SCREENSHOT)
  : join(tempDir("apf-screenshot-"), "screenshot.png");
const TYPES = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".json": "application/json", ".svg": "image/svg+xml" };

let failures = 0;
let passes = 0;
function info(message) {
  console.log(`  info ${message}`);
}
function check(condition, message) {
  if (condition) {
    passes += 1;
    console.log(`  ok   ${message}`);
  } else {
    failures += 1;
    console.log(`  FAIL ${message}`);
  }
}

if (!existsSync(join(dist, "apf_viewer_bg.wasm"))) {
  console.error("dist/ is missing: run `cargo xtask web` first");
  process.exit(2);
}

// Serve dist/ on 127.0.0.1 (a secure context), .wasm as application/wasm.
const server = createServer((req, res) => {
  const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
  const file = normalize(join(dist, path === "/" ? "index.html" : path));
  if (!file.startsWith(dist) || !existsSync(file)) {
    res.writeHead(404).end("not found");
    return;
  }
  res.writeHead(200, { "Content-Type": TYPES[extname(file)] ?? "application/octet-stream", "Cache-Control": "no-cache" });
  res.end(readFileSync(file));
});
await new Promise((r) => server.listen(0, "127.0.0.1", r));
const base = `http://127.0.0.1:${server.address().port}/`;

const executablePath = process.env.CHROMIUM ?? execSync("command -v chromium", { shell: "/bin/sh" }).toString().trim();
// A fresh user-data-dir each run (so no stored state or service worker carries over).
const chromiumArgs = [
  "--headless", "--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
];
const browser = await chromium.launchPersistentContext(tempDir("apf-chromium-"), {
  executablePath,
  headless: true,
  viewport: { width: 1280, height: 800 },
  args: chromiumArgs,
});
const page = browser.pages()[0] ?? (await browser.newPage());
// Every console error and warning is a failure (a user's console should stay clean): eframe's
// passive touch listeners and wgpu's WebGPU probe each logged one on every load or gesture.
const consoleErrors = [];
const watchConsole = (p) => {
  p.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") consoleErrors.push(`${m.type()}: ${m.text()}`); });
  p.on("pageerror", (e) => consoleErrors.push(`pageerror: ${e.message}`));
};
watchConsole(page);

const state = async () => JSON.parse(await page.evaluate(() => window.apf.state_json()));
const frames = (n) => page.evaluate((n) => new Promise((r) => {
  let k = 0;
  const f = () => (++k >= n ? r() : requestAnimationFrame(f));
  requestAnimationFrame(f);
}), n);
const toScreen = (x, y) => page.evaluate(([x, y]) => window.apf.world_to_screen(x, y), [x, y]);
async function ready() {
  await page.waitForFunction(() => window.apf && window.apf.state_json() && window.apf.world_to_screen(0, 0), null, { timeout: 120000 });
  await frames(5);
}
async function waitOnset() {
  await page.waitForFunction(() => JSON.parse(window.apf.state_json()).frame.onset_done, null, { timeout: 120000 });
  await frames(3);
}
// Where egui drew a named widget (window.apf.widget), and a real mouse click on it; the side
// panel is scrolled with the wheel until it is in view.
const widget = async (name) => JSON.parse((await page.evaluate((n) => window.apf.widget(n), name)) ?? "null");
async function clickWidget(name) {
  let w = await widget(name);
  for (let k = 0; k < 40 && w && (w.y > 760 || w.y < 40 || !w.visible); k++) {
    await page.mouse.move(1230, 420);
    await page.mouse.wheel(0, w.y < 40 ? -250 : 250);
    await frames(4);
    w = await widget(name);
  }
  if (!w || !w.visible) throw new Error(`the widget ${name} is not in view: ${JSON.stringify(w)}`);
  await page.mouse.click(w.x, w.y);
  await frames(4);
}
const preset = (name) => readFileSync(join(root, "assets/scenes", `${name}.json`), "utf8");
const b64url = (text) => Buffer.from(text, "utf8").toString("base64url");
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

try {
  console.log(`APF Lab browser test at ${base}`);
  await page.goto(base);
  await ready();
  check(!(await page.evaluate(() => window.apf.has_panicked())), "the app runs without a panic");
  let s = await state();
  // The first visit opens "What am I looking at?"; a real click on "Got it" closes it.
  check(s.frame.help_open === true, "the first visit opens the introduction");
  check(typeof s.frame.graphics === "string" && s.frame.graphics.startsWith("wgpu on WebGL2"), `the help names the graphics backend (${s.frame.graphics})`);
  await clickWidget("help_close");
  s = await state();
  check(s.frame.help_open === false, "Got it closes the introduction");
  check(s.scene && s.analysis && s.simulation && s.frame, "state_json has scene, analysis, simulation and frame");
  check(typeof s.frame.compute_ms === "number" && typeof s.frame.fps === "number", "frame has compute_ms and fps");
  check(s.simulation.outcome === "reached", `the default scene reaches the goal (${s.simulation.outcome})`);
  check(s.analysis.table1.length === 11, "the analysis carries Table 1");
  await waitOnset();
  s = await state();
  check(typeof s.analysis.attractors[0].numeric_alpha_onset === "number", "the numeric onset finished across frames");

  // Pixel checks: the heatmap (viridis), the path (orange) and the attractor marker (magenta).
  const shot = PNG.sync.read(await page.screenshot());
  const px = (x, y) => { const i = (Math.round(y) * shot.width + Math.round(x)) * 4; return [shot.data[i], shot.data[i + 1], shot.data[i + 2]]; };
  const near = (c, t, tol) => Math.abs(c[0] - t[0]) + Math.abs(c[1] - t[1]) + Math.abs(c[2] - t[2]) <= tol;
  let viridisish = 0, orange = 0, total = 0;
  for (let y = 60; y < shot.height - 60; y += 4) {
    for (let x = 10; x < shot.width - 420; x += 4) {
      const c = px(x, y);
      total += 1;
      if (c[2] > c[1] * 0.4 && c[0] < 140 && c[2] > 60) viridisish += 1;
      if (near(c, [255, 140, 30], 60)) orange += 1;
    }
  }
  check(viridisish / total > 0.3, `the heatmap fills the canvas (${(100 * viridisish / total).toFixed(0)}% viridis-blue pixels)`);
  check(orange > 20, `the robot path is drawn (${orange} orange samples)`);
  const a0 = s.scene.attractors[0].position;
  const [ax, ay] = await toScreen(a0[0], a0[1]);
  // The attractor's magenta diamond (#ff40c8, apf_figure's style table).
  let magenta = 0;
  for (let dy = -4; dy <= 4; dy++) for (let dx = -4; dx <= 4; dx++) if (near(px(ax + dx, ay + dy), [255, 64, 200], 90)) magenta += 1;
  check(magenta > 10, `the attractor marker is at world_to_screen (${magenta} magenta pixels)`);

  // Drag the attractor with the mouse and measure the per-frame compute while dragging.
  const before = s.analysis.attractors[0];
  const target = [a0[0], a0[1] - 0.35];
  const [tx, ty] = await toScreen(target[0], target[1]);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  const computeMs = [];
  const steps = 30;
  for (let k = 1; k <= steps; k++) {
    await page.mouse.move(ax + ((tx - ax) * k) / steps, ay + ((ty - ay) * k) / steps);
    await frames(1);
    computeMs.push((await state()).frame.compute_ms);
  }
  await page.mouse.up();
  await frames(4);
  s = await state();
  const moved = s.scene.attractors[0].position;
  check(Math.hypot(moved[0] - target[0], moved[1] - target[1]) < 0.02, `the attractor followed the mouse to (${moved.map((v) => v.toFixed(3))})`);
  check(s.analysis.attractors[0].x_prime !== before.x_prime && s.analysis.attractors[0].alpha_tilde !== before.alpha_tilde, "the analysis changed with the drag");
  // Measured and reported, not asserted: a timing depends on the machine, not only on the code.
  check(computeMs.length > 0 && computeMs.every((ms) => Number.isFinite(ms) && ms >= 0), `every frame of the drag reports its compute time (${computeMs.length} frames)`);
  const dragMedian = median(computeMs);
  info(`median per-frame compute while dragging is ${dragMedian.toFixed(2)} ms (target < 16 ms; max ${Math.max(...computeMs).toFixed(2)} ms, grid ${s.frame.grid_nodes})`);
  console.log(`  info fps ${s.frame.fps.toFixed(1)}, compute_ms samples: ${computeMs.map((v) => v.toFixed(1)).join(" ")}`);

  // Play with a real click on ▶ Play: t runs to the end of the run at the default 4×.
  await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
  await frames(3);
  s = await state();
  const playEnd = s.playback.end;
  await clickWidget("play");
  check((await state()).playback.playing === true, "a click on Play starts the playback");
  await page.waitForFunction(() => { const p = JSON.parse(window.apf.state_json()).playback; return !p.playing; }, null, { timeout: 180000 });
  s = await state();
  check(Math.abs(s.playback.time - playEnd) < 1e-9 && playEnd > 10, `Play ran to the end at ${s.playback.speed}× (t = ${s.playback.time.toFixed(2)} s of ${playEnd.toFixed(2)} s)`);

  // Screen readers (issue 10): the page mirrors egui's AccessKit tree as ARIA elements, so the
  // side panel's controls are exposed by role and name, and activating one works like a click.
  {
    const mirror = page.locator("#apf_a11y");
    const buttons = await mirror.getByRole("button").count();
    const sliders = await mirror.getByRole("slider").count();
    const spins = await mirror.getByRole("spinbutton").count();
    check(buttons >= 30 && sliders >= 2 && spins >= 5, `the page exposes the controls to screen readers (${buttons} buttons, ${sliders} sliders, ${spins} number fields)`);
    const alpha = mirror.getByRole("slider", { name: "α_a" });
    check((await alpha.count()) === 1, "the α_a slider is exposed by its name");
    const before = Number(await alpha.getAttribute("aria-valuenow"));
    check(Math.abs(before - (await state()).analysis.attractors[0].alpha) < 1e-9, `its aria-valuenow is α_a (${before})`);
    await mirror.getByRole("button", { name: "▶ Play" }).dispatchEvent("click");
    await frames(4);
    check((await state()).playback.playing === true, "activating the exposed Play button starts the playback");
    await mirror.getByRole("button", { name: /Pause/ }).dispatchEvent("click");
    await frames(4);
    check((await state()).playback.playing === false, "and the exposed Pause button pauses it");
    // The keyboard on the exposed slider: focus it, then an arrow key increments α_a.
    await alpha.focus();
    await page.keyboard.press("ArrowRight");
    await frames(6);
    const after = (await state()).analysis.attractors[0].alpha;
    check(after > before, `ArrowRight on the exposed α_a slider raises α_a (${before} → ${after})`);
    // And the next ones too: the mirror keeps the focus on the slider as the panel changes
    // (a reordered element lost it, so only the first press worked).
    for (let k = 0; k < 2; k++) {
      await page.keyboard.press("ArrowRight");
      await frames(6);
    }
    const third = (await state()).analysis.attractors[0].alpha;
    const focused = await page.evaluate(() => document.activeElement?.getAttribute("aria-label"));
    check(third > after && focused === "α_a", `two more presses raise it again (${after} → ${third}), the focus still on the slider (${focused})`);
    // Select all (Ctrl+A) over the canvas selects none of the mirror's text: the browser painted
    // its selection's blue marks over the UI.
    await page.mouse.click(300, 600);
    await page.keyboard.press("Control+a");
    await frames(3);
    const selected = await page.evaluate(() => window.getSelection().toString().length);
    check(selected === 0, `Ctrl+A selects none of the mirror's text (${selected} characters)`);
    await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
    await frames(3);
  }

  // The field on the GPU and the 3D view (issue 11). Frame intervals are measured and
  // reported, not asserted: with SwiftShader (software GL) they depend on the machine.
  {
    await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
    await frames(3);
    s = await state();
    check(s.frame.renderer === "gpu", `the heatmap and isolines are drawn by the GPU field pass (${s.frame.renderer})`);
    const dragIntervals = async () => {
      const at = await toScreen(...(await state()).scene.attractors[0].position);
      await page.mouse.move(at[0], at[1]);
      await page.mouse.down();
      const times = [];
      const computes = [];
      const start = await page.evaluate(() => performance.now());
      const framesBefore = (await state()).frame.frames;
      let last = start;
      for (let k = 1; k <= 16; k++) {
        await page.mouse.move(at[0] + 2 * k, at[1] + k);
        await frames(1);
        const now = await page.evaluate(() => performance.now());
        times.push(now - last);
        last = now;
        computes.push((await state()).frame.compute_ms);
      }
      // A step of the pointer takes two of the app's frames here (the input's and the next),
      // so the frame interval is the time over the frames drawn, not the time of a step.
      const drawn = (await state()).frame.frames - framesBefore;
      await page.mouse.up();
      await frames(3);
      await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
      await frames(3);
      return [(last - start) / Math.max(drawn, 1), median(computes), median(times), drawn];
    };
    const [gpuFrame, gpuCompute, gpuStep, gpuDrawn] = await dragIntervals();
    check((await page.evaluate(() => window.apf.set_renderer("cpu"))) === null && (await state()).frame.renderer === "cpu", "set_renderer('cpu') switches to the CPU path");
    const [cpuFrame, cpuCompute, cpuStep, cpuDrawn] = await dragIntervals();
    await page.evaluate(() => window.apf.set_renderer("gpu"));
    await frames(2);
    info(`dragging the attractor, GPU path (at ${s.frame.field_resolution}× resolution, ${s.frame.graphics}): frames ${gpuFrame.toFixed(0)} ms apart (${gpuDrawn} frames over 16 pointer steps of ${gpuStep.toFixed(0)} ms, median), compute ${gpuCompute.toFixed(2)} ms; CPU path: ${cpuFrame.toFixed(0)} ms (${cpuDrawn} frames, steps of ${cpuStep.toFixed(0)} ms), compute ${cpuCompute.toFixed(2)} ms; ratio ${(cpuFrame / gpuFrame).toFixed(2)}`);
    // The 3D view: switch to it, orbit with a drag, and see the canvas change.
    const canvasShot = async () => (await page.screenshot({ clip: { x: 0, y: 60, width: 880, height: 700 } })).toString("base64");
    check((await page.evaluate(() => window.apf.set_view("3d"))) === null, "set_view('3d') is accepted");
    await frames(4);
    s = await state();
    check(s.frame.view === "3d" && !(await page.evaluate(() => window.apf.has_panicked())), `the 3D view is shown (${s.frame.view})`);
    // SwiftShader is a software rasteriser: the 3D view is drawn without multisampling there.
    check(s.frame.surface_samples === 1, `the 3D view takes one sample per pixel on software GL (${s.frame.surface_samples})`);
    const before3d = await canvasShot();
    const orbitBefore = s.frame.orbit.azimuth;
    await page.mouse.move(450, 420);
    await page.mouse.down();
    const orbitTimes = [];
    const orbitStart = await page.evaluate(() => performance.now());
    const orbitFramesBefore = (await state()).frame.frames;
    let last = orbitStart;
    for (let k = 1; k <= 10; k++) {
      await page.mouse.move(450 + 12 * k, 420);
      await frames(1);
      const now = await page.evaluate(() => performance.now());
      orbitTimes.push(now - last);
      last = now;
    }
    const orbitDrawn = (await state()).frame.frames - orbitFramesBefore;
    const orbitFrame = (last - orbitStart) / Math.max(orbitDrawn, 1);
    await page.mouse.up();
    await frames(3);
    s = await state();
    const after3d = await canvasShot();
    check(Math.abs(s.frame.orbit.azimuth - orbitBefore) > 10 && after3d !== before3d, `a drag orbits the camera (azimuth ${orbitBefore.toFixed(0)}° → ${s.frame.orbit.azimuth.toFixed(0)}°) and the picture changes`);
    // The pointer over the surface reads the field at the ground point under it.
    await page.mouse.move(450, 420);
    await frames(2);
    const hover3d = (await state()).frame.hover;
    check(Array.isArray(hover3d) && hover3d.every(Number.isFinite), `the pointer on the surface reads the point under it (${JSON.stringify(hover3d)})`);
    info(`orbiting the 3D view (256×256 mesh, heights ${s.frame.surface_heights}): frames ${orbitFrame.toFixed(0)} ms apart (${orbitDrawn} frames over 10 pointer steps of ${median(orbitTimes).toFixed(0)} ms, median), against ${gpuFrame.toFixed(0)} ms dragging in 2D: ${(orbitFrame / gpuFrame).toFixed(2)}×`);
    await page.evaluate(() => window.apf.set_view("split"));
    await frames(3);
    check((await state()).frame.view === "split" && !(await page.evaluate(() => window.apf.has_panicked())), "the split view shows both without a panic");
    await page.evaluate(() => window.apf.set_view("2d"));
    await frames(3);
    check(typeof (await page.evaluate(() => window.apf.set_view("4d"))) === "string", "set_view refuses an unknown view with a message");
    check((await page.evaluate(() => window.apf.set_layer("streamlines", false))) === null && !(await state()).frame.layers.includes("streamlines"), "set_layer hides a layer (state_json().frame.layers)");
    await page.evaluate(() => window.apf.set_layer("streamlines", true));
    check((await state()).frame.layers.includes("streamlines"), "and shows it again");
    check(/unknown id/.test(await page.evaluate(() => window.apf.set_layer("contours", true))), "set_layer refuses an unknown layer with a message");
  }

  // Presets through load_scene_json.
  for (const [name, outcome] of [["paper-test1", "reached"], ["paper-test2", "reached"], ["paper-fig2b-local-minimum", "stuck"],
    ["room-with-a-door", "reached"], ["polygon-l-shape", "reached"], ["crossing-obstacle", "reached"],
    ["paper-test1-short-sight", "reached"], ["paper-test1-short-sight-noisy", "reached"]]) {
    const result = await page.evaluate((t) => window.apf.load_scene_json(t), preset(name));
    await frames(2);
    s = await state();
    check(result === null && s.simulation.outcome === outcome && !(await page.evaluate(() => window.apf.has_panicked())),
      `${name}: load_scene_json gives null and the outcome is ${s.simulation.outcome}`);
  }
  await frames(3);

  // Walls and polygons on the GPU path; a moving obstacle at the timeline's time.
  {
    await page.evaluate((t) => window.apf.load_scene_json(t), preset("room-with-a-door"));
    await frames(3);
    s = await state();
    check(s.frame.renderer === "gpu" && s.analysis.obstacles[0].kind === "wall",
      `the room's walls are drawn by the ${s.frame.renderer} path and analysed as walls`);
    if (process.env.APF_SCREENSHOT_ROOM) {
      await page.screenshot({ path: process.env.APF_SCREENSHOT_ROOM });
    }
    await page.evaluate((t) => window.apf.load_scene_json(t), preset("crossing-obstacle"));
    await frames(3);
    const before = (await state()).analysis.obstacles[0].position;
    const seek = await page.evaluate(() => window.apf.seek(16));
    await frames(4);
    s = await state();
    const after = s.analysis.obstacles[0].position;
    check(seek === null && s.frame.shown_time === 16 && Math.abs(after[1] - before[1] - 2.4) < 1e-9,
      `seeking to 16 s shows the crossing obstacle there: y ${before[1]} -> ${after[1]}, shown at ${s.frame.shown_time} s`);
    if (process.env.APF_SCREENSHOT_CROSSING) {
      await page.screenshot({ path: process.env.APF_SCREENSHOT_CROSSING });
    }
    await page.evaluate(() => window.apf.seek(0));
    await frames(2);
  }

  // Bad JSON: one message, scene unchanged.
  const sceneBefore = JSON.stringify((await state()).scene);
  const bad = await page.evaluate(() => window.apf.load_scene_json('{"goal": {"position": [1, 2], "sigma": -1}}'));
  check(bad === "This is not a scene APF Lab can open: goal.sigma: must be a finite number greater than zero, got -1. Your scene is unchanged.", `bad JSON gives one message: ${bad}`);
  const notJson = await page.evaluate(() => window.apf.load_scene_json("{ nope"));
  check(typeof notJson === "string" && !notJson.includes("\n"), `malformed JSON gives one line: ${notJson}`);
  check(JSON.stringify((await state()).scene) === sceneBefore, "the scene is unchanged after bad JSON");

  // A share link opens its scene (fresh load), padded base64 accepted too.
  const test2 = JSON.parse(preset("paper-test2"));
  await page.goto("about:blank");
  await page.goto(`${base}#scene=${b64url(JSON.stringify(test2))}`);
  await ready();
  s = await state();
  check(s.scene.attractors.length === 0 && s.scene.obstacles.length === 1 && s.simulation.outcome === "reached", "a share link loads its scene (test 2)");
  const padded = Buffer.from(preset("paper-test3")).toString("base64").replace(/\+/g, "-").replace(/\//g, "_");
  await page.evaluate((h) => { location.hash = h; }, `scene=${padded}`);
  await frames(5);
  s = await state();
  check(s.scene.attractors.length === 1 && Math.abs(s.scene.attractors[0].alpha_ratio - 0.9) < 1e-12, "a padded share link (hash change) loads test 3");

  // A bad link: one message, scene unchanged.
  const beforeBad = JSON.stringify(s.scene);
  await page.evaluate(() => { location.hash = "scene=%%%not-base64"; });
  await frames(5);
  s = await state();
  check(JSON.stringify(s.scene) === beforeBad, "a bad link leaves the scene unchanged");
  check(typeof s.frame.error === "string" && s.frame.error.startsWith("This link cannot be opened") && s.frame.error.endsWith("Your scene is unchanged."), `a bad link says what happened and that the scene is unchanged: ${s.frame.error}`);

  // The README screenshot: the default scene with the onset computed, written to $APF_SCREENSHOT
  // (APF_SCREENSHOT=../../docs/screenshot.png refreshes the README's) or to a temporary file.
  await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
  await page.mouse.move(5, 5);
  await waitOnset();
  await frames(10);
  mkdirSync(dirname(screenshotPath), { recursive: true });
  writeFileSync(screenshotPath, await page.screenshot());
  console.log(`  info screenshot saved to ${screenshotPath}${process.env.APF_SCREENSHOT ? "" : " (removed at the end: set APF_SCREENSHOT to keep it)"}`);

  // The lesson, clicked through with the mouse on the real widgets (window.apf.widget says
  // where egui drew them; the side panel is scrolled with the wheel until they are in view).
  // The lesson's halo is a highlighter yellow-green (190, 255, 0), a colour no symbol uses.
  const haloNear = async (x, y, r) => {
    const img = PNG.sync.read(await page.screenshot());
    let n = 0;
    for (let dy = -r; dy <= r; dy += 1) for (let dx = -r; dx <= r; dx += 1) {
      const i = (Math.round(y + dy) * img.width + Math.round(x + dx)) * 4;
      const [cr, cg, cb] = [img.data[i], img.data[i + 1], img.data[i + 2]];
      if (cg > 200 && cr > 130 && cr < 230 && cb < 90) n += 1;
    }
    return n;
  };
  s = await state();
  const goal = s.scene.goal.position;
  const [gx, gy] = await toScreen(goal[0], goal[1]);
  const haloBefore = await haloNear(gx, gy, 22);
  check(s.lesson.open === false, "the lesson starts closed");
  await clickWidget("lesson_header");
  s = await state();
  check(s.lesson.open && s.lesson.step === 0 && s.lesson.highlight === "Goal", `a click opens the lesson at step 1 (${s.lesson.title}, highlight ${s.lesson.highlight})`);
  const haloAfter = await haloNear(gx, gy, 22);
  check(haloAfter > haloBefore + 40, `the canvas highlights the goal for step 1 (${haloBefore} -> ${haloAfter} halo pixels)`);
  const lessonSteps = [s.lesson.step];
  const highlights = new Set([s.lesson.highlight]);
  for (let k = 1; k < 12; k++) {
    await clickWidget("lesson_next");
    s = await state();
    lessonSteps.push(s.lesson.step);
    highlights.add(s.lesson.highlight);
  }
  check(lessonSteps.join(",") === "0,1,2,3,4,5,6,7,8,9,10,11", `"Next" steps through all 12 steps (${lessonSteps.join(",")}; last: ${s.lesson.title})`);
  check(highlights.size >= 6, `the steps highlight ${highlights.size} different things (${[...highlights].join(", ")})`);
  await clickWidget("lesson_header");
  check((await state()).lesson.open === false, "a second click closes the lesson");

  // Export the figure: a real click on the button, a real download, compared with `apf render`.
  const [svgDownload] = await Promise.all([page.waitForEvent("download", { timeout: 60000 }), clickWidget("export_svg")]);
  const svg = readFileSync(await svgDownload.path(), "utf8");
  const count = (text, tag) => text.split(tag).length - 1;
  check(svgDownload.suggestedFilename() === "apf-figure.svg" && svg.startsWith("<svg") && svg.trimEnd().endsWith("</svg>"), `the SVG export downloads apf-figure.svg (${svg.length} bytes)`);
  check(count(svg, "<image") === 1 && svg.includes("U_t") && count(svg, "<text") > 20, `the SVG has the heatmap, the colorbar label and ${count(svg, "<text")} text elements`);
  if (process.env.APF_BIN) {
    const dir = tempDir("apf-render-");
    writeFileSync(join(dir, "scene.json"), JSON.stringify((await state()).scene));
    execSync(`"${process.env.APF_BIN}" render scene.json --out cli.svg --size 1600x1200`, { cwd: dir });
    const cli = readFileSync(join(dir, "cli.svg"), "utf8");
    const tags = ["<path", "<text", "<circle", "<line", "<image", "<polygon"];
    const same = tags.every((t) => count(cli, t) === count(svg, t));
    // Every coordinate outside the heatmap raster, compared to 0.01 px.
    const numbersOf = (text) => text.replace(/href="data:[^"]*"/g, "").match(/-?\d+(\.\d+)?/g) ?? [];
    const [a, b] = [numbersOf(svg), numbersOf(cli)];
    const largest = a.length === b.length ? Math.max(0, ...a.map((v, k) => Math.abs(v - b[k]))) : Infinity;
    check(same && largest <= 0.01, `the viewer's SVG is \`apf render\` of the same scene (${tags.map((t) => `${t.slice(1)} ${count(svg, t)}/${count(cli, t)}`).join(", ")}; ${a.length} numbers, largest difference ${largest})`);
    console.log(`  info the two SVGs are ${cli === svg ? "byte-identical" : `not byte-identical (${svg.length} vs ${cli.length} bytes; wasm and native libm may differ in the last bit)`}`);
  } else {
    console.log("  info APF_BIN is not set: the comparison with `apf render` was not run");
  }
  // The PNG is rasterised by the browser's canvas (resvg stays out of the wasm): the same picture
  // as `apf render`'s PNG (resvg), up to anti-aliasing and the fonts of the labels.
  const [pngDownload] = await Promise.all([page.waitForEvent("download", { timeout: 60000 }), clickWidget("export_png")]);
  const pngBytes = readFileSync(await pngDownload.path());
  const png = PNG.sync.read(pngBytes);
  check(pngDownload.suggestedFilename() === "apf-figure.png" && png.width === 1600 && png.height === 1200, `the PNG export is ${png.width}x${png.height}`);
  await page.waitForFunction(() => JSON.parse(window.apf.state_json()).frame.last_export?.name === "apf-figure.png", null, { timeout: 10000 });
  const reported = (await state()).frame.last_export;
  check(reported.bytes === pngBytes.length, `the app reports the PNG it made (${reported.bytes} bytes; the download has ${pngBytes.length})`);
  if (process.env.APF_BIN) {
    const dir = tempDir("apf-render-");
    writeFileSync(join(dir, "scene.json"), JSON.stringify((await state()).scene));
    execSync(`"${process.env.APF_BIN}" render scene.json --out cli.png --size 1600x1200`, { cwd: dir });
    const cli = PNG.sync.read(readFileSync(join(dir, "cli.png")));
    // Channels composited over white, then compared pixel by pixel.
    const over = (img, k, c) => img.data[4 * k + c] * (img.data[4 * k + 3] / 255) + 255 * (1 - img.data[4 * k + 3] / 255);
    let total = 0;
    let far = 0;
    const pixels = png.width * png.height;
    for (let k = 0; k < pixels && cli.width === png.width && cli.height === png.height; k++) {
      let worst = 0;
      for (let c = 0; c < 3; c++) {
        const d = Math.abs(over(png, k, c) - over(cli, k, c));
        total += d;
        worst = Math.max(worst, d);
      }
      if (worst > 64) far += 1;
    }
    const mean = total / (3 * pixels);
    // Anti-aliased edges and the labels' glyphs differ between the two rasterisers; the heatmap,
    // the lines and the markers must not: a mean under 3/255 and under 2% of pixels off by more
    // than a quarter of the range.
    check(cli.width === png.width && mean < 3 && far / pixels < 0.02, `the browser's PNG is \`apf render\`'s picture (mean difference ${mean.toFixed(2)}/255; ${(100 * far / pixels).toFixed(2)}% of pixels off by more than 64/255)`);
  }

  // Figure 12a with one click, then a 300-run sweep: the runs spread over frames, the UI keeps drawing.
  await clickWidget("sweep_header");
  await clickWidget("sweep_figure_12a");
  await page.waitForFunction(() => { const s = JSON.parse(window.apf.state_json()).sweep; return s && s.done === s.total; }, null, { timeout: 60000 });
  s = await state();
  check(s.scene.attractors[0].alpha_ratio === 0.9 && s.sweep.param === "attractors.0.alpha_ratio" && s.sweep.total === 6, `the Figure 12a button loads test 3 and sweeps α/α̃ (${s.sweep.rows.map((r) => r.value.toFixed(2)).join(", ")})`);
  check(s.sweep.rows.every((r) => r.outcome === "reached" && r.side === "right"), `all six runs reach the goal on the attractor's side (${s.sweep.rows.map((r) => `${r.outcome}/${r.side}`).join(", ")})`);
  // The figure now carries the family: the figure of `apf render --sweep` with the same settings.
  const [familyDownload] = await Promise.all([page.waitForEvent("download", { timeout: 60000 }), clickWidget("export_svg")]);
  const familySvg = readFileSync(await familyDownload.path(), "utf8");
  const familyGroup = familySvg.split('<g id="family">')[1]?.split("</g>")[0] ?? "";
  check(count(familyGroup, "<path") === 12 && familySvg.includes("α_a[0] = 0.4 α̃ … 0.9 α̃ (6 runs)"), `the SVG export of the sweep draws its six paths with the legend entry (${count(familyGroup, "<path")} paths in the family group)`);
  if (process.env.APF_BIN) {
    const dir = tempDir("apf-render-");
    writeFileSync(join(dir, "scene.json"), JSON.stringify((await state()).scene));
    execSync(`"${process.env.APF_BIN}" render scene.json --out cli.svg --sweep attractors.0.alpha_ratio --from 0.4 --to 0.9 --count 6`, { cwd: dir });
    const cli = readFileSync(join(dir, "cli.svg"), "utf8");
    // The family group's coordinates, compared to 0.01 px (wasm and native maths may differ in
    // the last bit, which the two-decimal SVG would almost never show).
    const numbers = (text) => (text.split('<g id="family">')[1]?.split("</g>")[0] ?? "").match(/-?\d+(\.\d+)?/g) ?? [];
    const [ours, theirs] = [numbers(familySvg), numbers(cli)];
    const worst = ours.length === theirs.length ? Math.max(0, ...ours.map((v, k) => Math.abs(v - theirs[k]))) : Infinity;
    check(ours.length > 1000 && worst <= 0.01 && cli.includes("α_a[0] = 0.4 α̃ … 0.9 α̃ (6 runs)"), `the family matches \`apf render --sweep\` of the same settings (${ours.length} numbers, largest difference ${worst} px, same legend)`);
    console.log(`  info the two Figure 12a SVGs are ${cli === familySvg ? "byte-identical" : "not byte-identical"}`);
  }
  const started = await page.evaluate(() => window.apf.start_sweep("robot.start.1", -0.3, 0.3, 300));
  check(started === null, `start_sweep accepts a 300-run sweep (${started})`);
  const progress = [];
  const intervals = await page.evaluate(() => new Promise((resolve) => {
    const out = [];
    let last = performance.now();
    const tick = (now) => {
      const s = JSON.parse(window.apf.state_json()).sweep;
      out.push([now - last, s.done]);
      last = now;
      if (s.done < s.total && out.length < 2000) requestAnimationFrame(tick); else resolve(out);
    };
    requestAnimationFrame(tick);
  }));
  for (const [, done] of intervals) progress.push(done);
  const partial = new Set(progress.filter((d) => d > 0 && d < 300)).size;
  const frameMs = intervals.slice(1).map(([dt]) => dt);
  s = await state();
  check(s.sweep.done === 300 && partial >= 3, `the sweep finished over ${intervals.length} frames with ${partial} partial states (incremental, not one blocking call)`);
  console.log(`  info sweep: at most ${s.frame.jobs_ms.toFixed(1)} ms of background jobs in one frame (budget 10 ms + one step); frames ${median(frameMs).toFixed(0)} ms apart (median), ${Math.max(...frameMs).toFixed(0)} ms at most: with SwiftShader (software GL) a full repaint costs most of that`);
  const sides = new Set(s.sweep.rows.map((r) => r.side));
  check(sides.has("left") && sides.has("right"), `across start heights the family passes o0 on both sides (${[...sides].join(", ")})`);
  check(typeof (await state()).frame.error !== "string", "no error after the exports and sweeps");

  // The heaviest scenes validation accepts (issue 8): 64 obstacles and 64 attractors heaped on one
  // spot with extreme γ, and a 2·10⁶-tick run. The app must take them without a panic and say
  // when a search ran out of its budget; the per-frame compute is reported, not asserted.
  {
    const heap = {
      goal: { position: [2.5, 0], sigma: 1e-6 },
      obstacles: Array.from({ length: 64 }, (_, k) => ({ position: [1.25 + 0.01 * k, 0.01 * (k % 5)], beta: 1e6, gamma: k % 2 ? 1e8 : 1e-6 })),
      attractors: Array.from({ length: 64 }, (_, k) => ({ position: [0.64 + 0.01 * k, -0.46], alpha: 1e6, gamma: k % 2 ? 1e-6 : 1e8 })),
    };
    const long = { goal: { position: [10000, 0] }, obstacles: [{ position: [0, 0.3] }], robot: { start: [-9999, 0], control_rate: 20, max_time: 99999 } };
    for (const [name, scene] of [["64+64 heaped, extreme γ", heap], ["a 2·10⁶-tick run", long]]) {
      const [result, loadMs] = await page.evaluate((t) => {
        const t0 = performance.now();
        const r = window.apf.load_scene_json(t);
        return [r, performance.now() - t0];
      }, JSON.stringify(scene));
      check(result === null, `${name}: accepted (${result})`);
      info(`${name}: loading and analysing it blocked the page for ${loadMs.toFixed(0)} ms`);
      // The search and the runs fill in over frames (a fixed amount of work each): wait for
      // the analysis to finish, and report each frame's compute.
      const computes = [];
      for (let k = 0; k < 600; k++) {
        await frames(1);
        if (await page.evaluate(() => window.apf.has_panicked())) {
          check(false, `${name}: panicked: ${await page.evaluate(() => window.apf.panic_message())}`);
          break;
        }
        const now = await state();
        computes.push(now.frame.compute_ms);
        if (!now.frame.busy.includes("analysis")) break;
      }
      check(!(await state()).frame.busy.includes("analysis"), `${name}: the analysis finished over ${computes.length} frames`);
      const s = await state();
      check(!(await page.evaluate(() => window.apf.has_panicked())), `${name}: no panic`);
      info(`${name}: per-frame compute max ${Math.max(...computes).toFixed(1)} ms, median ${median(computes).toFixed(1)} ms over ${computes.length} frames; critical points complete: ${s.analysis.critical_points_complete}; outcome ${s.simulation.outcome}`);
      if (name.startsWith("64+64")) {
        check(s.analysis.critical_points_complete === false && s.analysis.table1[10].status === "unknown",
          `${name}: the search says it ran out of budget and Table 1 step 11 is unknown, not pass (${s.analysis.table1[10].status})`);
      }
    }
    await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
    await frames(3);
  }

  // Offline, as the service worker promises: the last scene comes back without a network.
  {
    await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test2"));
    await frames(3);
    const saved = JSON.stringify((await state()).scene);
    // eframe stores the app state every 3 s (auto_save_interval).
    await page.waitForTimeout(4500);
    await frames(2);
    await page.evaluate(() => navigator.serviceWorker.ready);
    await browser.setOffline(true);
    await page.reload();
    await ready();
    s = await state();
    check(JSON.stringify(s.scene) === saved && s.frame.help_open === false, `offline, a reload starts the app from the service worker's cache with the last scene (test 2) and no introduction`);
    await browser.setOffline(false);
  }

  // A phone: 390×844 CSS px, touch only. The canvas comes first and the panel is a bottom
  // sheet; a finger drags the attractor, a pinch zooms, two fingers pan. At one device pixel per
  // CSS px: with an emulated devicePixelRatio, headless Chromium reports the canvas's
  // devicePixelContentBoxSize in CSS px, so eframe would lay the UI out at half the width (a
  // real phone reports device pixels).
  {
    const mobileBrowser = await chromium.launch({ executablePath, headless: true, args: chromiumArgs });
    const phone = await (await mobileBrowser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, isMobile: true, hasTouch: true })).newPage();
    watchConsole(phone);
    const phoneState = async () => JSON.parse(await phone.evaluate(() => window.apf.state_json()));
    const phoneFrames = (n) => phone.evaluate((n) => new Promise((r) => { let k = 0; const f = () => (++k >= n ? r() : requestAnimationFrame(f)); requestAnimationFrame(f); }), n);
    const phoneWidget = async (name) => JSON.parse((await phone.evaluate((n) => window.apf.widget(n), name)) ?? "null");
    const cdp = await phone.context().newCDPSession(phone);
    const touch = async (type, points) => {
      await cdp.send("Input.dispatchTouchEvent", { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
      await phoneFrames(1);
    };
    // One gesture: fingers from `from` to `to` (arrays of [x, y]) in `steps` moves.
    const gesture = async (from, to, steps = 12) => {
      await touch("touchStart", from);
      for (let k = 1; k <= steps; k++) {
        await touch("touchMove", from.map(([x, y], i) => [x + ((to[i][0] - x) * k) / steps, y + ((to[i][1] - y) * k) / steps]));
      }
      await touch("touchEnd", []);
      await phoneFrames(3);
    };
    try {
      await phone.goto(base);
      await phone.waitForFunction(() => window.apf && window.apf.state_json() && window.apf.world_to_screen(0, 0), null, { timeout: 120000 });
      await phoneFrames(5);
      let p = await phoneState();
      check(p.frame.help_open === true, "phone: the first visit opens the introduction");
      // The window settles its size over a few frames before its button is where it stays.
      let close = await phoneWidget("help_close");
      for (let k = 0; k < 30 && !(close && close.visible); k++) {
        await phoneFrames(2);
        close = await phoneWidget("help_close");
      }
      await phoneFrames(4);
      close = await phoneWidget("help_close");
      check(close && close.visible && close.x > 0 && close.x < 390 && close.y < 844, `phone: its close button is on screen (${JSON.stringify(close)})`);
      await phone.touchscreen.tap(close.x, close.y);
      await phoneFrames(4);
      check((await phoneState()).frame.help_open === false, "phone: a tap on Got it closes it");
      const a = (await phoneState()).scene.attractors[0].position;
      const goalAt = await phone.evaluate(([x, y]) => window.apf.world_to_screen(x, y), (await phoneState()).scene.goal.position);
      const [ax, ay] = await phone.evaluate(([x, y]) => window.apf.world_to_screen(x, y), a);
      check(ax > 0 && ax < 390 && goalAt[0] > ax && goalAt[0] < 390, `phone: the canvas spans the screen (attractor at x = ${ax.toFixed(0)}, goal at x = ${goalAt[0].toFixed(0)} of 390 px)`);
      const sheet = await phoneWidget("sheet_toggle");
      check(sheet && sheet.visible, "phone: the panel is a sheet opened from the toolbar");
      // A finger drags the attractor 60 px down.
      await gesture([[ax, ay]], [[ax, ay + 60]]);
      p = await phoneState();
      const moved = p.scene.attractors[0].position;
      const [mx, my] = await phone.evaluate(([x, y]) => window.apf.world_to_screen(x, y), moved);
      check(Math.hypot(mx - ax, my - (ay + 60)) < 6, `phone: a finger drags the attractor (to ${mx.toFixed(0)}, ${my.toFixed(0)}; aimed at ${ax.toFixed(0)}, ${(ay + 60).toFixed(0)})`);
      // A pinch in empty space zooms in; the scene does not change.
      const scene = JSON.stringify(p.scene);
      const view = p.frame.camera;
      const [cx, cy] = [195, 250];
      await gesture([[cx - 30, cy], [cx + 30, cy]], [[cx - 110, cy], [cx + 110, cy]]);
      p = await phoneState();
      check(p.frame.camera.scale > 2 * view.scale && JSON.stringify(p.scene) === scene, `phone: a pinch zooms in (scale ${view.scale.toFixed(0)} -> ${p.frame.camera.scale.toFixed(0)} px/m) and moves nothing`);
      // Two fingers pan.
      const zoomed = p.frame.camera;
      await gesture([[cx - 40, cy], [cx + 40, cy]], [[cx - 40 + 80, cy], [cx + 40 + 80, cy]]);
      p = await phoneState();
      const panned = (zoomed.center[0] - p.frame.camera.center[0]) * p.frame.camera.scale;
      check(Math.abs(panned - 80) < 16 && Math.abs(p.frame.camera.scale / zoomed.scale - 1) < 0.05 && JSON.stringify(p.scene) === scene, `phone: two fingers pan the view 80 px (${panned.toFixed(0)} px) and move nothing`);
      // The paper's scene again (loading fits the view), then the sheet opens with a tap; the
      // α slider's section is in it; the README's phone screenshot.
      await phone.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
      await phoneFrames(4);
      await phone.touchscreen.tap(sheet.x, sheet.y);
      await phoneFrames(6);
      const lesson = await phoneWidget("lesson_header");
      check(lesson && lesson.visible && lesson.y > 844 * 0.3, `phone: the sheet shows the panel under the canvas (the lesson's header at y = ${lesson?.y.toFixed(0)})`);
      const phoneShot = process.env.APF_SCREENSHOT_PHONE ? resolve(process.env.APF_SCREENSHOT_PHONE) : join(dirname(screenshotPath), "screenshot-phone.png");
      writeFileSync(phoneShot, await phone.screenshot());
      console.log(`  info phone screenshot saved to ${phoneShot}`);
      check(!(await phone.evaluate(() => window.apf.has_panicked())), "phone: no panic");
    } finally {
      await mobileBrowser.close();
    }
  }

  check(!(await page.evaluate(() => window.apf.has_panicked())), "no panic at the end");
  check(consoleErrors.length === 0, `no console error${consoleErrors.length ? `: ${consoleErrors.join(" | ")}` : ""}`);
} catch (error) {
  failures += 1;
  console.log(`  FAIL ${error.stack ?? error}`);
} finally {
  await browser.close();
  server.close();
  for (const dir of temporary) rmSync(dir, { recursive: true, force: true });
}
console.log(failures === 0 ? "browser test: all checks passed" : `browser test: ${failures} check(s) failed`);
console.log(`browser: ${passes} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
