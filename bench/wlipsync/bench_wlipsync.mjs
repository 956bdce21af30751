// Times wLipSync (npm `wlipsync` 1.3.1, a WASM port of uLipSync's MFCC lip sync) offline in
// node on the same 16 kHz mono audio as bench/bench_features.cpp, for bench/RESULTS.md.
//
// wLipSync ships as a WebAudio AudioWorklet, but its worklet (dist/audio-processor.js) is a thin
// loop over the exports of dist/wlipsync.wasm: load_profile / precompute_profile, set_input,
// a ring buffer from get_input_buffer, and execute(index), which low-passes, downsamples,
// pre-emphasises, windows, FFTs, mel-filters and DCTs the last `sampleCount` samples and scores
// them against the profile. This script drives those same exports, so no browser is needed.
// A profile normally comes from Unity calibration; the package ships none, so a synthetic
// 5-viseme x 32-record profile is built (scores are meaningless, the work per call is not).
//
// usage: node bench_wlipsync.mjs [GRID video dir] [hop samples ...]
//   decodes every *.mpg with ffmpeg to 16 kHz mono float (not timed), then times execute()
//   called every `hop` samples: 512 (the worklet's default blockSize) and 160 (10 ms, the
//   analysis rate of voxface features).
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const videoDir = process.argv[2] ?? join(here, '../../../shared/data/grid-s1/video');
const hops = process.argv.length > 3 ? process.argv.slice(3).map(Number) : [512, 160];
const rate = 16000;

const clips = readdirSync(videoDir).filter((f) => f.endsWith('.mpg')).sort().map((f) => {
  const raw = execFileSync('ffmpeg', ['-v', 'error', '-i', join(videoDir, f), '-vn', '-ac', '1',
    '-ar', String(rate), '-f', 'f32le', '-'], { maxBuffer: 1 << 26 });
  return new Float32Array(raw.buffer, raw.byteOffset, raw.byteLength / 4);
});
const seconds = clips.reduce((s, c) => s + c.length, 0) / rate;

const profile = { targetSampleRate: 16000, sampleCount: 1024, melFilterBankChannels: 30,
  compareMethod: 2, mfccNum: 5, mfccDataCount: 32, useStandardization: false };
let seed = 12345;  // deterministic LCG for the synthetic calibration records
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) * 20 - 10;

async function instantiate() {
  const memory = new WebAssembly.Memory({ initial: 4 });
  const wasm = readFileSync(join(here, 'node_modules/wlipsync/dist/wlipsync.wasm'));
  const { instance } = await WebAssembly.instantiate(wasm, { env: { memory } });
  const x = instance.exports;
  const raw = x.load_profile(profile.targetSampleRate, profile.sampleCount,
    profile.melFilterBankChannels, profile.compareMethod, profile.mfccNum,
    profile.mfccDataCount, profile.useStandardization ? 1 : 0);
  const view = new DataView(memory.buffer, raw, profile.mfccNum * profile.mfccDataCount * 12 * 4);
  for (let i = 0; i < profile.mfccNum * profile.mfccDataCount * 12; i++)
    view.setFloat32(4 * i, random(), true);
  x.precompute_profile();
  x.set_input(rate);
  const size = x.get_input_buffer_size();
  return { x, ring: new Float32Array(memory.buffer, x.get_input_buffer(), size), size };
}

for (const hop of hops) {
  const { x, ring, size } = await instantiate();
  let calls = 0, checksum = 0;
  const start = process.hrtime.bigint();
  for (const clip of clips) {
    let index = 0, sinceLast = 0;
    for (let i = 0; i < clip.length; i++) {
      ring[index] = clip[i];
      index = (index + 1) % size;
      if (++sinceLast === hop) {
        checksum += x.execute(index);
        ++calls;
        sinceLast = 0;
      }
    }
  }
  const elapsed = Number(process.hrtime.bigint() - start) / 1e9;
  console.log(`wlipsync hop ${hop}: ${seconds.toFixed(1)} s of audio (${clips.length} clips), ` +
    `${calls} execute() calls in ${elapsed.toFixed(3)} s = ${(seconds / elapsed).toFixed(0)}x ` +
    `real time (checksum ${checksum})`);
}
