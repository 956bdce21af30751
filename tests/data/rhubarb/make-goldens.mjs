// Regenerates the Rhubarb goldens that voxface's own code must not write (README.md here):
//   bbaf2n-wasm.json   what Rhubarb Lip Sync itself (npm rhubarb-lip-sync-wasm, pinned in
//                      tools/js/package-lock.json) gives for GRID s1 clip bbaf2n with its sentence
//                      as dialog text: the real analysis, recorded as the port returns it;
//   bbaf2n.tsv, bbaf2n.json, bbaf2n-24fps.dat, bbaf2n-60fps-pb.dat
//                      those cues as Rhubarb 1.14's exporters lay them out;
//   hello-there.dat, hello-there-pb.dat
//                      the cues of Rhubarb's documented "Hello there!" (hello-there.tsv, copied
//                      from its documentation) as its DAT exporter lays them out.
// The layouts follow Rhubarb's exporters (rhubarb/src/exporters/{Tsv,Json,Dat}Exporter.cpp,
// read for this script; voxface's writers are in src/export/ and share no code with it). The
// XML goldens are checked by the test itself against Boost.PropertyTree, the library Rhubarb's
// XmlExporter writes them with (tests/export/rhubarb_format_test.cpp).
//
// Usage: node tests/data/rhubarb/make-goldens.mjs [--check] [SHARED_DIR]   (default: ../shared
// beside the repository; needs the ffmpeg CLI and `scripts/install-deps` for tools/js). It
// rewrites the files here; `git diff tests/data/rhubarb` should then show no change. --check
// writes nothing and exits 1 naming each file that would change (CTest RhubarbGoldensShared), 77
// when the clip or the port is missing.
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, "../../..");
const args = process.argv.slice(2);
const check = args[0] === "--check";
if (check) args.shift();
const shared = resolve(args[0] ?? process.env.VOX_SHARED_DIR ?? join(repo, "..", "shared"));
const clip = join(shared, "data/grid-s1/video/bbaf2n.mpg");
const port = join(repo, "tools/js/node_modules/rhubarb-lip-sync-wasm/dist/index.js");
for (const [path, what] of [[clip, "the shared data's GRID clip"], [port, "the port (scripts/install-deps)"]]) {
  if (!existsSync(path)) {
    console.error(`make-goldens: ${path}: not found (${what})${check ? ": skipped" : ""}`);
    process.exit(check ? 77 : 1);
  }
}
const { Rhubarb } = await import(port);

// Rhubarb keeps time in whole centiseconds. The port's cue times are such values printed as
// seconds; its last end is the clip's own length (2.978 s), which Rhubarb's timeline, counting
// whole centiseconds of audio, ends at 297.
const centiseconds = (t) => {
  const cs = t * 100;
  return Math.abs(cs - Math.round(cs)) < 1e-6 ? Math.round(cs) : Math.floor(cs);
};
// Rhubarb's formatDuration: seconds with two decimals.
const seconds = (cs) => (cs / 100).toFixed(2);

// Cues into Rhubarb's continuous timeline: a later cue overwrites what an earlier one set over
// its range (Timeline::set), neighbours of one shape are one cue. The port returns its cues
// before that (some overlap). Returns {cues: [{start, end, value}] in centiseconds, end}.
function timeline(raw) {
  const end = centiseconds(Math.max(...raw.map((c) => c.end)));
  const at = new Array(end).fill("X");
  for (const c of raw) for (let t = centiseconds(c.start); t < Math.min(centiseconds(c.end), end); ++t) at[t] = c.value;
  const cues = [];
  for (let t = 0; t < end; ++t) {
    if (cues.length && cues[cues.length - 1].value === at[t]) cues[cues.length - 1].end = t + 1;
    else cues.push({ start: t, end: t + 1, value: at[t] });
  }
  return { cues, end };
}

// TsvExporter: "start<TAB>shape" per cue, then the end with the closed mouth (X, in the default
// shape set).
const tsv = ({ cues, end }) => cues.map((c) => `${seconds(c.start)}\t${c.value}\n`).join("") + `${seconds(end)}\tX\n`;

// JsonExporter: hand-formatted, the sound file's absolute path escaped, cues one a line.
const json = ({ cues, end }, soundFile) =>
  "{\n" +
  '  "metadata": {\n' +
  `    "soundFile": ${JSON.stringify(soundFile)},\n` +
  `    "duration": ${seconds(end)}\n` +
  "  },\n" +
  '  "mouthCues": [\n' +
  cues.map((c) => `    { "start": ${seconds(c.start)}, "end": ${seconds(c.end)}, "value": "${c.value}" }`).join(",\n") +
  "\n  ]\n}\n";

// DatExporter: "MohoSwitch1", then "frame shape" at each cue's start, frame = 1 + the whole
// frames before it; a cue falling on a frame already written is left out, and the closing X
// moves one frame on when its frame is taken. Preston Blair's names on request.
const prestonBlair = { A: "MBP", B: "etc", C: "E", D: "AI", E: "O", F: "U", G: "FV", H: "L", X: "rest" };
function dat({ cues, end }, fps, usePrestonBlair) {
  const name = (s) => (usePrestonBlair ? prestonBlair[s] : s);
  const frame = (cs) => 1 + Math.trunc(fps * (cs / 100));
  let out = "MohoSwitch1\n";
  let last = 0;
  for (const c of cues) {
    const f = frame(c.start);
    if (f === last) continue;
    out += `${f} ${name(c.value)}\n`;
    last = f;
  }
  let f = frame(end);
  if (f === last) ++f;
  return out + `${f} ${name("X")}\n`;
}

// The documented cues, read from the documentation's own TSV.
function cuesOfTsv(text) {
  const lines = text.trim().split("\n").map((l) => l.split("\t"));
  const cues = lines.slice(0, -1).map(([t, value], i) => ({
    start: centiseconds(Number(t)), end: centiseconds(Number(lines[i + 1][0])), value }));
  return { cues, end: centiseconds(Number(lines[lines.length - 1][0])) };
}

const changed = [];
const write = (name, text) => {
  if (!check) writeFileSync(join(here, name), text);
  else if (readFileSync(join(here, name), "utf8") !== text) changed.push(name);
};

const hello = cuesOfTsv(readFileSync(join(here, "hello-there.tsv"), "utf8"));
write("hello-there.dat", dat(hello, 24, false));
write("hello-there-pb.dat", dat(hello, 24, true));

// bbaf2n's sound as the port takes it: 16 kHz mono s16 PCM.
const pcm = execFileSync("ffmpeg", ["-v", "error", "-i", clip, "-vn", "-ac", "1", "-ar", "16000", "-f", "s16le", "-"],
                         { maxBuffer: 1 << 26 });
// (The port prints its progress and cues on stderr as it works.)
const result = await Rhubarb.getLipSync(pcm, { dialogText: "bin blue at f two now" });
const raw = result.mouthCues.map(({ start, end, value }) => ({ start, end, value }));
write("bbaf2n-wasm.json",
      '{"source": "rhubarb-lip-sync-wasm 0.1.8, Rhubarb.getLipSync(16 kHz mono s16 of GRID s1 bbaf2n.mpg, ' +
      "dialogText 'bin blue at f two now')\",\n \"mouthCues\": [\n" +
      raw.map((c) => "  " + JSON.stringify(c)).join(",\n") + "\n]}\n");
const grid = timeline(raw);
const sound = "/home/anim/grid/bbaf2n.wav";  // where the goldens say the sound was
write("bbaf2n.tsv", tsv(grid));
write("bbaf2n.json", json(grid, sound));
write("bbaf2n-24fps.dat", dat(grid, 24, false));
write("bbaf2n-60fps-pb.dat", dat(grid, 60, true));
console.log(`make-goldens: ${raw.length} cues from Rhubarb, ${grid.cues.length} on its timeline, ending at ${seconds(grid.end)} s`);
if (changed.length) {
  console.error(`make-goldens: differ from what Rhubarb and its exporters' layouts give now: ${changed.join(", ")}`);
  process.exit(1);
}
