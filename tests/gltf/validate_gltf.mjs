#!/usr/bin/env node
// validate_gltf.mjs FILE(.glb|.gltf): Khronos glTF-Validator on the file, as viewers and DCC tools
// trust it. Prints the counts and every message on a line; exits 1 on any error or warning (infos
// and hints are allowed), 77 when tools/js/node_modules is missing (CTest's skip), 2 on bad usage.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const modules = path.resolve(here, '../../tools/js/node_modules');
const file = process.argv[2];
if (!file || process.argv.length > 3) {
  console.error('usage: validate_gltf.mjs FILE.glb|FILE.gltf');
  process.exit(2);
}
let validator;
try {
  validator = createRequire(path.join(modules, 'x.js'))('gltf-validator');
} catch {
  console.log(`SKIP: gltf-validator is not installed in ${modules} (run scripts/install-deps)`);
  process.exit(77);
}

function fail(problem) {
  console.log(`FAIL: ${file}: ${problem}`);
  process.exit(1);
}
const bytes = new Uint8Array(await readFile(file).catch((e) => fail(`cannot read: ${e.message}`)));
// The validator throws, rather than reports, when the bytes are neither GLB nor JSON.
const report = await validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 0, // every message, not the first 100
  // voxface's files are self-contained (GLB chunk or data: URIs): any external URI is a defect,
  // so a request for one fails and the validator reports it as an error.
  externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri} (file must be self-contained)`)),
}).catch((e) => fail(`not glTF: ${e.message ?? e}`));
const severity = ['error', 'warning', 'info', 'hint'];
const i = report.issues;
const info = report.info || {};
console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints` +
  ` (validator ${report.validatorVersion}; ${info.drawCallCount ?? 0} draw calls, ${info.totalVertexCount ?? 0} vertices,` +
  ` ${info.materialCount ?? 0} materials, ${info.animationCount ?? 0} animations, morph targets ${info.hasMorphTargets ? 'yes' : 'no'})`);
for (const m of i.messages) console.log(`  ${severity[m.severity]} ${m.code} ${m.pointer ?? '-'}: ${m.message}`);
if (i.numErrors || i.numWarnings) {
  const first = i.messages.find((m) => m.severity <= 1);
  fail(`glTF-Validator found ${i.numErrors} errors and ${i.numWarnings} warnings, first ${first.code} at ${first.pointer ?? '-'}: ${first.message}`);
}
console.log(`PASS: ${file} is valid glTF 2.0`);
