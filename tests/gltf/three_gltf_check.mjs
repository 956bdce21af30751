#!/usr/bin/env node
// three_gltf_check.mjs FILE(.glb|.gltf) OUTDIR: three.js (GLTFLoader, AnimationMixer, WebGL) in
// headless Debian chromium shows the file's face and its animation moves it.
//
// Serves three_gltf_check.html, tools/js/node_modules/three and the file on 127.0.0.1 (an
// ephemeral port; module scripts do not load from file://), opens the page in chromium with
// software WebGL (SwiftShader), and waits for the page to POST its figures. Writes
// OUTDIR/first.png, OUTDIR/most_different.png and OUTDIR/three_gltf_check.json, then checks:
//   * the mesh covers at least MIN_COVERAGE of the frame at both times (not empty, not culled);
//   * inside the screen box of the most-moving vertices the two images differ by a mean absolute
//     difference of at least MIN_DIFF (the animation visibly moves the face);
//   * every primitive's morphTargetInfluences equal the track's weights (the channel binds), and
//     its morphTargetDictionary is extras.targetNames in order.
// Exit 0 pass, 1 fail (one line 'FAIL: FILE: ...'), 77 skip (no chromium or no tools/js), 2 usage.
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const MIN_DIFF = 4 / 255;
const MIN_COVERAGE = 0.1;
const TIMEOUT_MS = 25000;
// --use-angle=swiftshader: WebGL on the CPU whatever GPU the machine has (or lacks), so the
// images do not depend on it; --enable-unsafe-swiftshader: chromium no longer falls back to
// SwiftShader for WebGL without it. The rest keep a test browser from reaching anything.
const FLAGS = ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox',
  '--no-first-run', '--no-default-browser-check', '--mute-audio', '--disable-extensions',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--hide-scrollbars', '--force-device-scale-factor=1', '--window-size=480,384'];

const here = path.dirname(fileURLToPath(import.meta.url));
const three = path.resolve(here, '../../tools/js/node_modules/three');
const [file, outDir] = process.argv.slice(2);
if (!file || !outDir || process.argv.length > 4) {
  console.error('usage: three_gltf_check.mjs FILE.glb|FILE.gltf OUTDIR');
  process.exit(2);
}
// CHROMIUM may name another build; Debian's is /usr/bin/chromium.
const chromium = process.env.CHROMIUM || ['/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => existsSync(p));
if (!chromium) {
  console.log('SKIP: chromium is not installed (scripts/install-deps installs the Debian package)');
  process.exit(77);
}
if (!existsSync(path.join(three, 'build/three.module.js'))) {
  console.log(`SKIP: three is not installed in ${path.dirname(three)} (run scripts/install-deps)`);
  process.exit(77);
}
let model;
try {
  model = readFileSync(file);
} catch (e) {
  console.log(`FAIL: ${file}: cannot read: ${e.message}`);
  process.exit(1);
}
const started = Date.now();

// The static server: three's files, the page, the model; POST /result ends the wait.
const types = { '.js': 'text/javascript', '.html': 'text/html', '.json': 'application/json' };
let settle;
const result = new Promise((resolve) => { settle = resolve; });
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://localhost');
  if (req.method === 'POST' && url.pathname === '/result') {
    const parts = [];
    req.on('data', (c) => parts.push(c));
    req.on('end', () => {
      res.end('ok');
      try { settle(JSON.parse(Buffer.concat(parts).toString())); } catch (e) { settle({ error: `bad result: ${e.message}` }); }
    });
    return;
  }
  let body = null, type = 'application/octet-stream';
  if (url.pathname === '/') {
    body = readFileSync(path.join(here, 'three_gltf_check.html'));
    type = types['.html'];
  } else if (url.pathname === '/model') {
    body = model;
    type = model.subarray(0, 4).toString() === 'glTF' ? 'model/gltf-binary' : 'model/gltf+json';
  } else if (url.pathname.startsWith('/three/')) {
    const p = path.join(three, path.normalize(decodeURIComponent(url.pathname.slice(7))));
    if (p.startsWith(three + path.sep) && existsSync(p)) {
      body = readFileSync(p);
      type = types[path.extname(p)] || type;
    }
  }
  if (body === null) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'Content-Type': type, 'Cache-Control': 'no-store' }).end(body);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const port = server.address().port;

// Its own profile, so parallel runs do not share chromium's lock; its own process group, so the
// browser's helper processes end with it.
const profile = mkdtempSync(path.join(os.tmpdir(), 'vox-three-chromium-'));
const browser = spawn(chromium, [...FLAGS, `--user-data-dir=${profile}`, `http://127.0.0.1:${port}/`],
  { detached: true, stdio: ['ignore', 'ignore', 'pipe'] });
let stderr = '';
browser.stderr.on('data', (c) => { stderr = (stderr + c).slice(-4000); });
const exited = new Promise((resolve) => {
  browser.on('exit', (code, signal) => resolve(`exited ${code ?? signal}`));
  browser.on('error', (e) => resolve(`could not start (${e.message})`));
});
let timer;
const outcome = await Promise.race([
  result,
  exited.then((how) => ({ error: `chromium ${how} before the page reported`, browser: true })),
  new Promise((resolve) => {
    timer = setTimeout(() => resolve({ error: `no result from the page in ${TIMEOUT_MS / 1000} s`, browser: true }), TIMEOUT_MS);
  }),
]);
clearTimeout(timer);
try { process.kill(-browser.pid, 'SIGTERM'); } catch { /* already gone */ }
await Promise.race([exited, new Promise((resolve) => setTimeout(resolve, 3000))]);
try { process.kill(-browser.pid, 'SIGKILL'); } catch { /* already gone */ }
server.close();
rmSync(profile, { recursive: true, force: true });

function fail(problem) {
  console.log(`FAIL: ${file}: ${problem}`);
  process.exit(1);
}
if (outcome.error) {
  // chromium's own log only when the browser, not the page, failed; its D-Bus complaints are noise
  if (outcome.browser) console.log(stderr.split('\n').filter((l) => l && !l.includes('dbus')).slice(-15).join('\n'));
  else console.log(outcome.error);
  fail(`${outcome.browser ? '' : 'three.js page: '}${outcome.error.split('\n')[0]}`);
}

mkdirSync(outDir, { recursive: true });
const names = ['first.png', 'most_different.png'];
outcome.pngs.forEach((url, i) => writeFileSync(path.join(outDir, names[i]), Buffer.from(url.split(',')[1], 'base64')));
const figures = { file, ...outcome, pngs: names, seconds: (Date.now() - started) / 1000, chromium: FLAGS };
writeFileSync(path.join(outDir, 'three_gltf_check.json'), JSON.stringify(figures, null, 1) + '\n');

const f = figures;
console.log(`${file}: three r${f.three} on ${f.glRenderer}`);
console.log(`  ${f.meshes} primitives, ${f.targets} targets, ${f.keyframes} keyframes over ${f.duration.toFixed(3)} s;` +
  ` shots at keyframe 0 (t=${f.first.time.toFixed(3)} s) and ${f.most.keyframe} (t=${f.most.time.toFixed(3)} s,` +
  ` weights differ by ${f.most.weightDistance.toFixed(3)} in sum)`);
console.log(`  ${f.movingVertices} of ${f.vertices} vertices move most; their screen box ${f.box.join(',')};` +
  ` mean |difference| there ${(f.meanAbsDiff * 255).toFixed(2)}/255 (at least ${(MIN_DIFF * 255).toFixed(0)}/255)`);
console.log(`  the mesh covers ${(100 * f.coverage[0]).toFixed(1)}% and ${(100 * f.coverage[1]).toFixed(1)}% of the frame` +
  ` (at least ${100 * MIN_COVERAGE}%); influences vs the track: ${f.influenceError.toExponential(2)}; ${f.seconds.toFixed(1)} s`);
for (const w of f.warnings) console.log(`  three.js warning: ${w}`);
console.log(`  wrote ${names.map((n) => path.join(outDir, n)).join(', ')} and three_gltf_check.json`);

for (const [i, d] of f.morphTargetNames.entries()) {
  if (JSON.stringify(d) !== JSON.stringify(f.targetNames)) {
    fail(`primitive ${i}'s morph targets are named ${JSON.stringify(d)} in three.js, extras.targetNames is ${JSON.stringify(f.targetNames)}`);
  }
}
if (!(f.influenceError <= 1e-4)) fail(`the mixer set morphTargetInfluences ${f.influenceError} away from the track's weights`);
const thin = Math.min(...f.coverage);
if (thin < MIN_COVERAGE) {
  fail(`the mesh covers ${(100 * thin).toFixed(1)}% of the frame (< ${100 * MIN_COVERAGE}%): empty, or facing away from +z (culled)?`);
}
if (f.meanAbsDiff < MIN_DIFF) {
  fail(`the face does not move: mean |difference| ${(f.meanAbsDiff * 255).toFixed(2)}/255 < ${(MIN_DIFF * 255).toFixed(0)}/255` +
    ` in the box ${f.box.join(',')} of the most-moving vertices between keyframes 0 and ${f.most.keyframe}`);
}
console.log(`PASS: ${file}: three.js loads, animates and renders the face`);
