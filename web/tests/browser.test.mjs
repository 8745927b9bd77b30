// The browser test of APF Lab, in real Chromium (Debian's) through playwright-core.
//
// Run after `cargo xtask web` from web/tests: `npm ci && node browser.test.mjs`.
// Env: CHROMIUM (default: `command -v chromium`), APF_SCREENSHOT (default: ../../docs/screenshot.png).
import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import { execSync } from "node:child_process";
import { createServer } from "node:http";
import { mkdtempSync, readFileSync, writeFileSync, existsSync, mkdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, extname, join, normalize, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = join(root, "dist");
const screenshotPath = process.env.APF_SCREENSHOT ?? join(root, "docs/screenshot.png");
const TYPES = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".json": "application/json", ".svg": "image/svg+xml" };

let failures = 0;
let passes = 0;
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
const browser = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), "apf-chromium-")), {
  executablePath,
  headless: true,
  viewport: { width: 1400, height: 860 },
  args: [
    "--headless", "--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
  ],
});
const page = browser.pages()[0] ?? (await browser.newPage());
const consoleErrors = [];
page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
page.on("pageerror", (e) => consoleErrors.push(`pageerror: ${e.message}`));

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
const preset = (name) => readFileSync(join(root, "assets/scenes", `${name}.json`), "utf8");
const b64url = (text) => Buffer.from(text, "utf8").toString("base64url");
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

try {
  console.log(`APF Lab browser test at ${base}`);
  await page.goto(base);
  await ready();
  check(!(await page.evaluate(() => window.apf.has_panicked())), "the app runs without a panic");
  let s = await state();
  check(s.scene && s.analysis && s.simulation && s.frame, "state_json has scene, analysis, simulation and frame");
  check(typeof s.frame.compute_ms === "number" && typeof s.frame.fps === "number", "frame has compute_ms and fps");
  check(s.simulation.outcome === "reached", `the default scene reaches the goal (${s.simulation.outcome})`);
  check(s.analysis.table1.length === 11, "the analysis carries Table 1");
  await waitOnset();
  s = await state();
  check(typeof s.analysis.attractors[0].numeric_alpha_onset === "number", "the numeric onset finished across frames");

  // Pixel checks: the heatmap (viridis), the path (orange) and the attractor marker (cyan).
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
  let cyan = 0;
  for (let dy = -4; dy <= 4; dy++) for (let dx = -4; dx <= 4; dx++) if (near(px(ax + dx, ay + dy), [0, 220, 255], 90)) cyan += 1;
  check(cyan > 10, `the attractor marker is at world_to_screen (${cyan} cyan pixels)`);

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
  const dragMedian = median(computeMs);
  check(dragMedian < 16, `median per-frame compute while dragging is ${dragMedian.toFixed(2)} ms (< 16 ms; max ${Math.max(...computeMs).toFixed(2)} ms, grid ${s.frame.grid_nodes})`);
  console.log(`  info fps ${s.frame.fps.toFixed(1)}, compute_ms samples: ${computeMs.map((v) => v.toFixed(1)).join(" ")}`);

  // Presets through load_scene_json.
  for (const [name, outcome] of [["paper-test1", "reached"], ["paper-test2", "reached"], ["paper-fig2b-local-minimum", "stuck"]]) {
    const result = await page.evaluate((t) => window.apf.load_scene_json(t), preset(name));
    s = await state();
    check(result === null && s.simulation.outcome === outcome, `${name}: load_scene_json gives null and the outcome is ${s.simulation.outcome}`);
  }
  await frames(3);

  // Bad JSON: one message, scene unchanged.
  const sceneBefore = JSON.stringify((await state()).scene);
  const bad = await page.evaluate(() => window.apf.load_scene_json('{"goal": {"position": [1, 2], "sigma": -1}}'));
  check(bad === "goal.sigma: must be a finite number greater than zero, got -1", `bad JSON gives one message: ${bad}`);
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
  check(typeof s.frame.error === "string" && s.frame.error.startsWith("share link:"), `a bad link shows a message: ${s.frame.error}`);

  // The README screenshot: the default scene with the onset computed.
  await page.evaluate((t) => window.apf.load_scene_json(t), preset("paper-test1"));
  await page.mouse.move(5, 5);
  await waitOnset();
  await frames(10);
  mkdirSync(dirname(screenshotPath), { recursive: true });
  writeFileSync(screenshotPath, await page.screenshot());
  console.log(`  info screenshot saved to ${screenshotPath}`);

  check(!(await page.evaluate(() => window.apf.has_panicked())), "no panic at the end");
  check(consoleErrors.length === 0, `no console error${consoleErrors.length ? `: ${consoleErrors.join(" | ")}` : ""}`);
} catch (error) {
  failures += 1;
  console.log(`  FAIL ${error.stack ?? error}`);
} finally {
  await browser.close();
  server.close();
}
console.log(failures === 0 ? "browser test: all checks passed" : `browser test: ${failures} check(s) failed`);
console.log(`browser: ${passes} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
